using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Film.Footprints;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// The magnification of a point star behind a Schwarzschild lens, from the renderer's ray bundles
/// (<see cref="LensingMagnification"/>), against the exact point-lens magnification and its weak-field limit.
/// </summary>
public class PointLensMagnificationTests(ITestOutputHelper output)
{
    private const double M = 1, Distance = 1000;
    private const int Size = 201;
    private const double FovY = 30;

    /// <summary>
    /// Exact oracle for a static observer at r_O and a source at infinity: the photon seen θ off the hole's direction has
    /// impact parameter b = r_O sin θ / √(1 − 2M/r_O); followed backwards it sweeps Φ(b) = ∫ du/√G over u = 1/r from u_O
    /// in to the turning point u₊ and out to 0, G = 1/b² − u² + 2Mu³ (quadrature, substitution u = u₊ − t², composite
    /// Simpson with 4000 panels on each leg: smooth integrand, error ≪ 1e-10). The star's angle from the axis is
    /// β = π − Φ, and μ = |sin θ dθ / (sin β dβ)| (dβ/dθ by a central difference, δ = 1e-6 rad).
    /// </summary>
    private static double ExactMagnification(double theta)
    {
        double Beta(double t) => Math.PI - Sweep(Distance * Math.Sin(t) / Math.Sqrt(1 - 2 * M / Distance));
        const double d = 1e-6;
        double beta = Beta(theta), slope = (Beta(theta + d) - Beta(theta - d)) / (2 * d);
        return Math.Abs(Math.Sin(theta) / (Math.Sin(beta) * slope));
    }

    private static double Sweep(double b)
    {
        double G(double u) => 1 / (b * b) - u * u + 2 * M * u * u * u;
        double lo = 0, hi = 1 / (3 * M);
        for (int i = 0; i < 200; i++) { double mid = (lo + hi) / 2; if (G(mid) > 0) lo = mid; else hi = mid; }
        double top = lo, slopeAtTop = -2 * top + 6 * M * top * top; // G′(u₊) < 0
        double Leg(double from)
        {
            double T = Math.Sqrt(top - from);
            const int n = 4000;
            double h = T / n, sum = 0;
            for (int i = 0; i <= n; i++)
            {
                double t = i * h;
                double f = i == 0 ? 2 / Math.Sqrt(-slopeAtTop) : 2 * t / Math.Sqrt(G(top - t * t));
                sum += f * (i == 0 || i == n ? 1 : i % 2 == 1 ? 4 : 2);
            }
            return sum * h / 3;
        }
        return Leg(0) + Leg(1 / Distance);
    }

    private sealed class Probe(CameraDesc camera, double[] offsets) : IGeodesicTransportConsumer
    {
        public readonly double[] Measured = new double[offsets.Length], Theta = new double[offsets.Length], Rendered = new double[offsets.Length];

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            var film = new FilmCamera(camera);
            var pinhole = new PinholeCamera(camera);
            for (int i = 0; i < offsets.Length; i++)
            {
                double x = Size / 2.0 + offsets[i], y = Size / 2.0;
                Double3 d = pinhole.GenerateRay(0, 0, x, y).Direction.Normalized();
                Theta[i] = Math.Acos(d.X); // forward is +x
                Assert.True(LensingMagnification.TryMeasure(transport, film, x, y, 0.05, out Measured[i]), $"bundle at offset {offsets[i]} did not escape");
                // The renderer's own bundle: the sample's ray and its forward neighbours (RayBundle), as a render traces them.
                Assert.True(film.TryGenerateRay(x, y, 0.5, 0.5, out RayState3 ray));
                var sink = new Discard();
                TransportResult end = transport.Advance(ray, ref sink);
                Assert.True(RayBundle.TrySky(transport, film, x, y, 0.5, 0.5, end.Final.Direction.Normalized(), end.Universe, 1, out SkyFootprint f),
                    $"the renderer's bundle at offset {offsets[i]} did not escape");
                Rendered[i] = f.Magnification;
            }
        }
    }

    private struct Discard : ISegmentSink
    {
        public bool Accept(in RaySeg segment) => true;
    }

    /// <summary>
    /// Film points from just outside the shadow (secondary images, β &lt; 0) through the Einstein ring (θ_E = √(4M/r_O),
    /// 3.62°, where μ diverges) to 14° out. Tolerance 1e-3 relative against the exact μ: the bundle's central differences
    /// at h = 0.05 px (2.6e-4 rad) err by O((h/θ)²) ≲ 2e-5; DOPRI5 at 1e-11 moves end directions by ~1e-9, 1e-5 of the
    /// bundle's spread; the sky is read at r = 1e5 M, where the remaining bending (≈ 2Mb/r²) and the chart's O(M/r) are
    /// ≲ 1e-5 and smooth across the bundle. Far out (θ ≥ 3θ_E) the weak-field single-image μ₊ = ½ + (u² + 2)/(2u√(u² + 4))
    /// = 1/|1 − (θ_E/θ)⁴| must hold to 5e-3: it idealises small angles and a distant observer, which at 11–14° shift μ by
    /// about 0.3 % (a weak-field μ with the finite geometry — deflection (2M/b)(1 + cos θ), sky angles through sin —
    /// gives 1.0099 at 11° against the exact 1.0087).
    /// </summary>
    [Fact]
    public void BundleMagnificationMatchesThePointLens()
    {
        var camera = new CameraDesc
        {
            WorldFromCamera = Affine3.FromColumns(new Double3(0, -1, 0), new Double3(0, 0, 1), new Double3(-1, 0, 0), new Double3(-Distance, 0, 0)),
            FovYDegrees = FovY, Width = Size, Height = Size,
        };
        double thetaE = Math.Sqrt(4 * M / Distance);
        double[] degrees = [0.9, 1.6, 2.6, 3.3, 3.9, 4.6, 6.5, 11, 14];
        double[] offsets = Array.ConvertAll(degrees, g => Math.Tan(g * Math.PI / 180) / Math.Tan(FovY * Math.PI / 360) * Size / 2);
        var probe = new Probe(camera, offsets);
        var metric = new MetricDesc { Kind = MetricKind.Schwarzschild, Mass = M, Tolerance = 1e-11, EscapeRadius = 1e5, MaxSteps = 200_000 };
        TransportSelector.RunGeodesic(metric, camera, probe);
        for (int i = 0; i < degrees.Length; i++)
        {
            double theta = probe.Theta[i], exact = ExactMagnification(theta), mu = probe.Measured[i];
            double weak = 1 / Math.Abs(1 - Math.Pow(thetaE / theta, 4));
            output.WriteLine($"θ = {theta * 180 / Math.PI:F3}° (θ/θ_E {theta / thetaE:F3}): μ bundle {mu:G8}, exact {exact:G8} (rel {mu / exact - 1:E2}), weak field {weak:G6}");
            Assert.True(Math.Abs(mu / exact - 1) < 1e-3, $"θ = {theta}: μ {mu} vs exact {exact}");
            if (theta >= 3 * thetaE) Assert.True(Math.Abs(mu / weak - 1) < 5e-3, $"θ = {theta}: μ {mu} vs weak field {weak}");
            // The renderer's one-sided bundle (at one sample per pixel, as the probe's scale 1 asks: h = 1 px, the x
            // neighbour on the left) measures μ half an offset along film x (radially) from the sample: its error is
            // (h/2)·∂ln μ/∂x to first order, ∂ln μ/∂x from the exact oracle by central differences over a tenth of a
            // pixel. Bound: 1.5 times that plus 1e-3 (the bundle's second-order terms and the integrator, as above).
            double h = RayBundle.SkyOffsetFor(1);
            double pixel = FovY * Math.PI / 180 / Size, slope = (Math.Log(ExactMagnification(theta + pixel / 20)) - Math.Log(ExactMagnification(theta - pixel / 20))) / (pixel / 10) * pixel;
            double bound = 1.5 * h / 2 * Math.Abs(slope) + 1e-3, rendered = probe.Rendered[i];
            output.WriteLine($"   renderer's bundle (h = {h} px): μ {rendered:G8} (rel {rendered / exact - 1:E2}, bound {bound:E2})");
            Assert.True(Math.Abs(rendered / exact - 1) < bound, $"θ = {theta}: renderer's μ {rendered} vs exact {exact} (bound {bound:E2})");
        }
    }

    /// <summary>
    /// A point star behind the lens, rendered from a star-catalogue sky with ray footprints: the recorded flux (radiance
    /// × the pinhole's pixel solid angle cos³θ/f², summed over an image holding both of the star's images) against F·(μ₊ +
    /// μ₋), each μ from the exact oracle at the image angles θ± that solve β(θ) = ±β_s (bisection), with the unlensed sum F
    /// and the weak-field total (u² + 2)/(u√(u² + 4)) printed beside it. Bound: per image, the splat's error from the
    /// map bending within the tent's support, ε/2 + 3ε² with ε = |∂ln μ/∂x| per pixel there (the flat-space tests'
    /// rule, <c>StarSplatTests</c>), weighted by the image's share of the flux; the primary image at u = 2 is in the weak
    /// field (ε ≈ 1e-3), the faint secondary (3 % of the light) next to the shadow has ε ≈ 0.2.
    /// </summary>
    [Fact]
    public void LensedStarFluxMatchesThePointLensTotal()
    {
        const int size = 161;
        const double fov = 20;
        double thetaE = Math.Sqrt(4 * M / Distance), betaS = 2 * thetaE;
        double Beta(double t) => Math.PI - Sweep(Distance * Math.Sin(t) / Math.Sqrt(1 - 2 * M / Distance));
        double Solve(double target, double lo, double hi)
        {
            for (int i = 0; i < 100; i++) { double mid = (lo + hi) / 2; if ((Beta(mid) - target) * (Beta(lo) - target) > 0) lo = mid; else hi = mid; }
            return (lo + hi) / 2;
        }
        double plus = Solve(betaS, thetaE, 0.5), minus = Solve(-betaS, 6 * M / Distance, thetaE);
        double muPlus = ExactMagnification(plus), muMinus = ExactMagnification(minus);
        double pixel = fov * Math.PI / 180 / size;
        double Epsilon(double t) => Math.Abs(Math.Log(ExactMagnification(t + pixel / 20)) - Math.Log(ExactMagnification(t - pixel / 20))) * 10;
        double ePlus = Epsilon(plus), eMinus = Epsilon(minus);
        double bound = (muPlus * (ePlus / 2 + 3 * ePlus * ePlus) + muMinus * (eMinus / 2 + 3 * eMinus * eMinus)) / (muPlus + muMinus);

        var flux = new Double3(1e-3, 1e-3, 1e-3);
        var scene = new SceneDescription
        {
            Camera = new CameraDesc
            {
                WorldFromCamera = Affine3.FromColumns(new Double3(0, -1, 0), new Double3(0, 0, 1), new Double3(-1, 0, 0), new Double3(-Distance, 0, 0)),
                FovYDegrees = fov, Width = size, Height = size,
            },
            Background = new BackgroundDesc { Kind = BackgroundKind.Stars, Color = default, Stars = [new StarDesc(new Double3(Math.Cos(betaS), 0, Math.Sin(betaS)), flux)] },
            // No frequency shift: a static observer at r_O sees the sky blueshifted by 1/√(1 − 2M/r_O), which is not lensing.
            Metric = new MetricDesc { Kind = MetricKind.Schwarzschild, Mass = M, Tolerance = 1e-8, EscapeRadius = 1e4, MaxSteps = 200_000, Redshift = false },
        };
        float[] radiance = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, new RenderStats()).Radiance;
        double f = size / 2.0 / Math.Tan(fov * Math.PI / 360), recorded = 0;
        for (int y = 0; y < size; y++)
        for (int x = 0; x < size; x++)
        {
            double dx = x + 0.5 - size / 2.0, dy = y + 0.5 - size / 2.0, cos = f / Math.Sqrt(f * f + dx * dx + dy * dy);
            recorded += radiance[3 * (y * size + x)] * cos * cos * cos / (f * f);
        }
        double u = betaS / thetaE, weak = (u * u + 2) / (u * Math.Sqrt(u * u + 4)), exact = muPlus + muMinus;
        double error = recorded / flux.X / exact - 1;
        output.WriteLine($"star at β = {betaS * 180 / Math.PI:F3}° (u = {u}): images at {plus * 180 / Math.PI:F3}° (μ₊ {muPlus:F5}, ε {ePlus:E1}/px) and " +
            $"{minus * 180 / Math.PI:F3}° (μ₋ {muMinus:F5}, ε {eMinus:E1}/px); recorded {recorded / flux.X:F5} F, exact {exact:F5} F, weak field {weak:F5} F, " +
            $"unlensed 1 F; relative error {error:E2} (bound {bound:E2})");
        Assert.True(Math.Abs(error) < bound, $"lensed star flux {recorded / flux.X} F vs exact {exact} F (bound {bound:E2})");
    }
}
