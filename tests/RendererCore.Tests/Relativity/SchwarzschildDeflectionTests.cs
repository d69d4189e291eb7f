using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// Null geodesics of Schwarzschild (M = 1) in the Kerr–Schild Cartesian chart, whose x, y, z are the
/// Schwarzschild r, θ, φ in Cartesian form (only t differs), so swept azimuth is directly comparable with the
/// orbit integral φ = ∫ du/√(1/b² − u² + 2Mu³), u = 1/r, evaluated here by independent quadrature.
/// </summary>
public class SchwarzschildDeflectionTests
{
    private readonly ITestOutputHelper _out;
    public SchwarzschildDeflectionTests(ITestOutputHelper output) { _out = output; }

    private static readonly KerrSchildMetric Hole = KerrSchildMetric.Schwarzschild(1);

    /// <summary>
    /// A future-directed null ray in the z = 0 plane at x = −distance moving along +x with exactly
    /// L/E = b: covariant p = (−E, 1, 0, 0) gives L = −y·1, so y is iterated to y = b·E(y).
    /// </summary>
    internal static RayState4 StartWithImpactParameter<TMetric>(TMetric metric, double distance, double b)
        where TMetric : struct, IMetricField
    {
        double y = b;
        Vector4d x = default, p = default;
        for (int i = 0; i < 50; i++)
        {
            x = new Vector4d(0, -distance, y, 0);
            metric.InverseMetric(in x, out Metric4 inv);
            // g^tt E² − 2 g^tx E + g^xx = 0 for p = (−E, 1, 0, 0).
            double e = GeodesicTestKit.PositiveRoot(inv[0, 0], -2 * inv[0, 1], inv[1, 1]);
            p = new Vector4d(-e, 1, 0, 0);
            y = b * e;
        }
        metric.InverseMetric(in x, out Metric4 inverse);
        return new RayState4(in x, inverse.Apply(in p));
    }

    private static double Radius(in RayState4 s) => Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2] + s.X[3] * s.X[3]);

    /// <summary>Swept azimuth from r = r_s in to periapsis and out to r = r_s; or NaN when captured.</summary>
    private static double IntegratedSweep(double b, double distance, double tol, out int steps)
    {
        RayState4 start = StartWithImpactParameter(Hole, distance, b);
        double rs = Radius(in start);
        double sweep = 0, lastAngle = Math.Atan2(start.X[2], start.X[1]);
        bool captured = false;
        void Track(RayState4 s)
        {
            double angle = Math.Atan2(s.X[2], s.X[1]), d = angle - lastAngle;
            if (d > Math.PI) d -= 2 * Math.PI;
            if (d < -Math.PI) d += 2 * Math.PI;
            sweep += d; lastAngle = angle;
        }
        GeodesicTestKit.Integrate(Hole, start, tol,
            s =>
            {
                if (Hole.IsInsideHorizon(in s.X, 0.01)) { captured = true; return true; }
                double outward = s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3];
                return outward > 0 && Radius(in s) >= rs;
            },
            out steps, Track, s => captured ? 1 : Radius(in s) - rs);
        return captured ? double.NaN : sweep;
    }

    /// <summary>
    /// 2∫_{u_s}^{u0} du/√G(u), G = 1/b² − u² + 2Mu³, u0 the turning point. With u = u0 − s² and G(u0) = 0
    /// factored out, G = s²[(u + u0) − 2M(u² + u·u0 + u0²)], so the integrand is smooth (no 1/√ singularity
    /// and no cancellation near the turning point).
    /// </summary>
    internal static double ExactSweep(double b, double rs)
    {
        const double M = 1;
        double lo = 0, hi = 1 / (3 * M);
        for (int i = 0; i < 200; i++)
        {
            double mid = 0.5 * (lo + hi);
            if (mid * mid * (1 - 2 * M * mid) < 1 / (b * b)) lo = mid; else hi = mid;
        }
        double u0 = 0.5 * (lo + hi), us = rs > 0 ? 1 / rs : 0;
        double Integrand(double s)
        {
            double u = u0 - s * s;
            return 2 / Math.Sqrt(u + u0 - 2 * M * (u * u + u * u0 + u0 * u0));
        }
        return 2 * GeodesicTestKit.Integrate(Integrand, 0, Math.Sqrt(u0 - us), 1e-14);
    }

    [Theory]
    [InlineData(5.3)]
    [InlineData(6.0)]
    [InlineData(10.0)]
    [InlineData(30.0)]
    [InlineData(100.0)]
    [InlineData(1000.0)]
    public void SweptAzimuthMatchesTheOrbitIntegral(double b)
    {
        double distance = Math.Max(1000, 20 * b);
        double sweep = IntegratedSweep(b, distance, 1e-11, out int steps);
        double rs = Math.Sqrt(distance * distance + b * b);
        double exact = ExactSweep(b, rs);
        double error = Math.Abs(Math.Abs(sweep) - exact); // y = +b moving +x sweeps clockwise
        _out.WriteLine($"b = {b}: swept {sweep:R}, exact {exact:R}, |error| {error:E2}, {steps} steps, deflection ∞ {ExactSweep(b, 0) - Math.PI:E6}");
        // DOPRI5 at tol 1e-11 over 100–500 steps. Measured: 2.8e-10 rad at b = 5.3 (near-photon-sphere winding
        // amplifies local errors), 4e-11 at 6, ≤ 1e-11 beyond; the bound is 10× the worst measured.
        Assert.True(error < 3e-9, $"|error| = {error:E3}");
        // The start really has the requested b (L/E is what the oracle assumes).
        var fi = FirstIntegrals.Of(Hole, StartWithImpactParameter(Hole, distance, b));
        Assert.Equal(-b, fi.ImpactParameter, 1e-12 * b);
    }

    [Theory]
    [InlineData(100.0)]
    [InlineData(1000.0)]
    public void AsymptoticDeflectionMatchesTheWeakFieldSeries(double b)
    {
        double alpha = ExactSweep(b, 0) - Math.PI;
        double u = 1 / b;
        double series = 4 * u + 15 * Math.PI / 4 * u * u;
        // The series' next term is (128/3)(M/b)³; with it included the residual is the O((M/b)⁴) term
        // (3465π/64)(M/b)⁴. Both bounds at 1.5× their term.
        Assert.True(Math.Abs(alpha - series) < 1.5 * 128.0 / 3 * u * u * u, $"α = {alpha:R}, series {series:R}");
        Assert.True(Math.Abs(alpha - series - 128.0 / 3 * u * u * u) < 1.5 * 3465 * Math.PI / 64 * u * u * u * u);
    }

    [Theory]
    [InlineData(5.19, true)]
    [InlineData(5.20, false)]
    [InlineData(4.0, true)]
    [InlineData(5.25, false)]
    public void CapturedBelowTheCriticalImpactParameterEscapedAbove(double b, bool captured)
    {
        // b_c = √27 M ≈ 5.196: 5.19 and 5.20 are within 0.1% of it on either side.
        double sweep = IntegratedSweep(b, 1000, 1e-11, out _);
        Assert.Equal(captured, double.IsNaN(sweep));
    }
}
