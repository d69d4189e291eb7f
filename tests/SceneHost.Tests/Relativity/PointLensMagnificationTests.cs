using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;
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
        public readonly double[] Measured = new double[offsets.Length], Theta = new double[offsets.Length];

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
            }
        }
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
        }
    }
}
