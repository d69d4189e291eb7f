using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The disk crossing's coordinate time (TransportResult.DiskTime, what a disk pattern turns with) against independent
/// travel times: the straight-line distance in flat space, and the Schwarzschild quadrature
/// Δt = ∫ dr / ((1 − 2M/r)·√(1 − b²(1 − 2M/r)/r²)) over the ray's radial course (through its periapsis for far-side hits),
/// with b = L/E from the launch; and Ω at the crossing against Kerr's closed form 1/(r^{3/2} + a) (M = 1).
/// </summary>
public class DiskCrossingTimeTests(ITestOutputHelper output)
{
    [Theory]
    [InlineData(-60, 8, 30, 55, -12, -33)]  // down onto the near side
    [InlineData(-60, 8, 30, 80, -6, -30)]   // to the far side, over the disk
    [InlineData(10, -70, -20, -4, 75, 22)]  // from below
    public void FlatSpaceCrossingTimeIsMinusTheDistance(double ox, double oy, double oz, double dx, double dy, double dz)
    {
        var t = new GeodesicTransport<MinkowskiMetric, DormandPrince5<RayState4>>(default,
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 500), default, new ThinDisk(3, 60));
        var origin = new Double3(ox, oy, oz);
        var dir = new Double3(dx, dy, dz);
        SegmentRecorder rec = new();
        GeodesicResult r = t.AdvanceScene(new RayState3(origin, dir * (1 / dir.Length())), ref rec);
        Assert.True(r.HitDisk, $"ray ended {r.Transport.Termination}");
        // c = 1: a past-directed ray reaches the crossing one distance earlier. The crossing is located to 10⁻¹³ of a
        // step on the plane and k^t = −|k| holds to rounding, so 10⁻⁹ of the ~80 M distance is ample.
        double distance = (r.DiskPoint - origin).Length();
        output.WriteLine($"distance {distance:R}, t {r.Transport.DiskTime:R}, error {r.Transport.DiskTime + distance:E2}");
        Assert.True(Math.Abs(r.Transport.DiskTime + distance) < 1e-9 * distance, $"t = {r.Transport.DiskTime:R}, distance {distance:R}");
        Assert.Equal(0, r.Transport.DiskAngularVelocity); // flat space has no orbits to turn with
    }

    [Theory]
    [InlineData(-80, 0, 45, 70, 3, -45, false)]   // near side, still falling inward at the crossing
    [InlineData(-80, 0, 45, 80, 1, -36, true)]    // far side: passes its periapsis above the hole first
    [InlineData(-80, 10, 45, 78, -6, -38, true)]
    public void SchwarzschildCrossingTimeMatchesTheRadialQuadrature(double ox, double oy, double oz, double dx, double dy, double dz, bool farSide)
    {
        const double M = 1;
        var metric = new CartesianBoyerLindquistKerrMetric(M, 0); // BL time is Schwarzschild time
        var t = new GeodesicTransport<CartesianBoyerLindquistKerrMetric, DormandPrince5<RayState4>>(metric,
            new GeodesicSettings(tolerance: 1e-11, escapeRadius: 500), default, new ThinDisk(4, 60));
        var origin = new Double3(ox, oy, oz);
        var dir = new Double3(dx, dy, dz);
        var start = new RayState3(origin, dir * (1 / dir.Length()));
        RayState4 s0 = t.LaunchFromScene(in start);
        SegmentRecorder rec = new();
        GeodesicResult r = t.AdvanceScene(start, ref rec);
        Assert.True(r.HitDisk, $"ray ended {r.Transport.Termination}");

        // Constants of motion from the launch: E = (1 − 2M/r)|k^t|, L = |x × k| (these coordinates are Schwarzschild's
        // (r, θ, φ) written as X = r n, where r²(n × dn/dλ) = X × dX/dλ).
        double rc = origin.Length(), rd = r.DiskRadius;
        var x0 = new Double3(s0.X[1], s0.X[2], s0.X[3]);
        var k0 = new Double3(s0.K[1], s0.K[2], s0.K[3]);
        double b = Double3.Cross(x0, k0).Length() / ((1 - 2 * M / rc) * Math.Abs(s0.K[0]));
        var xe = new Double3(r.Final.X[1], r.Final.X[2], r.Final.X[3]);
        bool passedPeriapsis = Double3.Dot(xe, new Double3(r.Final.K[1], r.Final.K[2], r.Final.K[3])) > 0;
        Assert.Equal(farSide, passedPeriapsis);
        double periapsis = passedPeriapsis ? Periapsis(b, M, rd) : double.NaN;
        double travel = passedPeriapsis
            ? RadialTime(periapsis, periapsis, rc, b, M) + RadialTime(periapsis, periapsis, rd, b, M)
            : RadialTime(rd, rd, rc, b, M);
        double error = r.Transport.DiskTime + travel;
        output.WriteLine($"b = {b:F4}, r_min = {periapsis:F4}, r_disk = {rd:F4}, Δt = {travel:R}, DiskTime = {r.Transport.DiskTime:R}, error {error:E2}");
        // Integrator tolerance 10⁻¹¹ per step over a few hundred steps, the crossing found to 10⁻¹³ of a step, and the
        // quadrature's error below 10⁻¹²: 10⁻⁷ M over ~100 M leaves three orders of margin over the measured ≤ 5·10⁻¹¹ (near and far side alike).
        Assert.True(Math.Abs(error) < 1e-7, $"DiskTime {r.Transport.DiskTime:R} vs −{travel:R}");
        Assert.Equal(0, r.Transport.DiskAngularVelocity - Math.Sqrt(M / (rd * rd * rd)), 14);
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(0.9)]
    [InlineData(-0.5)]
    public void KerrCrossingTurnsWithTheProgradeKeplerianRate(double spin)
    {
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(1, spin),
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 200), default, new ThinDisk(3, 40));
        var dir = new Double3(60, -8, -38);
        SegmentRecorder rec = new();
        GeodesicResult r = t.AdvanceScene(new RayState3(new Double3(-60, 8, 30), dir * (1 / dir.Length())), ref rec);
        Assert.True(r.HitDisk);
        double rd = r.DiskRadius, expected = 1 / (rd * Math.Sqrt(rd) + spin);
        // Closed form in M = 1 units; both are one division of the same few roundings apart.
        Assert.True(Math.Abs(r.Transport.DiskAngularVelocity - expected) < 1e-14 * expected, $"Ω = {r.Transport.DiskAngularVelocity:R}, expected {expected:R}");
        Assert.True(r.Transport.DiskTime < 0, "camera rays are traced back in time");
    }

    /// <summary>The periapsis: the root of 1 − b²(1 − 2M/r)/r² = 0 between the photon sphere and <paramref name="above"/> (bisection).</summary>
    private static double Periapsis(double b, double m, double above)
    {
        static double F(double r, double b, double m) => 1 - b * b * (1 - 2 * m / r) / (r * r);
        double hi = above, lo = 3 * m; // (1 − 2M/r)/r² peaks at the photon sphere r = 3M
        Assert.True(F(lo, b, m) < 0 && F(hi, b, m) > 0, $"b = {b} has no periapsis outside 3M");
        for (int i = 0; i < 200; i++)
        {
            double mid = 0.5 * (lo + hi);
            if (F(mid, b, m) > 0) hi = mid; else lo = mid;
        }
        return hi;
    }

    /// <summary>
    /// ∫_{lo}^{hi} dr / ((1 − 2M/r)√(1 − b²(1 − 2M/r)/r²)), with r = <paramref name="origin"/> + u² (origin = lo = the
    /// periapsis removes its inverse square root), by composite Simpson on 20 000 intervals of the smooth integrand in u
    /// (its error is far below 10⁻¹²).
    /// </summary>
    private static double RadialTime(double origin, double lo, double hi, double b, double m)
    {
        double u0 = Math.Sqrt(lo - origin), u1 = Math.Sqrt(hi - origin);
        const int n = 20_000;
        double h = (u1 - u0) / n, sum = 0;
        for (int i = 0; i <= n; i++)
        {
            double u = u0 + i * h, r = origin + u * u, lapse = 1 - 2 * m / r;
            double root = 1 - b * b * lapse / (r * r);
            // dr = 2u du; at a periapsis (u = 0, root = 0) 2u/√root tends to 2/√(d root/dr).
            double g = u == 0 ? (root < 1e-9 ? 2 / Math.Sqrt(RootSlope(origin, b, m)) : 0) : 2 * u / Math.Sqrt(root);
            sum += g / lapse * (i == 0 || i == n ? 1 : i % 2 == 1 ? 4 : 2);
        }
        return sum * h / 3;
    }

    private static double RootSlope(double r, double b, double m) => b * b * (2 / (r * r * r) - 6 * m / (r * r * r * r));
}
