using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The thin-disk crossing under RKF45, whose <see cref="RungeKuttaFehlberg45{TState}.Interpolate"/> is the start-slope
/// quadratic (no continuous extension of its own order): the same rays as GeodesicTransportTests.DiskCrossingLandsOnThePlane.
/// </summary>
public class RkfDiskCrossingTests
{
    private readonly ITestOutputHelper _out;
    public RkfDiskCrossingTests(ITestOutputHelper output) { _out = output; }

    private struct Recorder : ISegmentSink
    {
        public List<RaySeg> Segments;
        public bool Accept(in RaySeg segment)
        {
            Segments.Add(segment);
            return true;
        }
    }

    [Theory]
    [InlineData(0.0, 0.02)]
    [InlineData(0.9, -0.05)]
    [InlineData(0.9, 0.3)]
    public void Rkf45DiskCrossingLandsOnThePlaneAndOnTheRay(double spin, double tilt)
    {
        var m = new KerrSchildMetric(1, spin);
        var t = new GeodesicTransport<KerrSchildMetric, RungeKuttaFehlberg45<RayState4>>(m,
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 200, maxStepFractionOfRadius: 1.0), default, new ThinDisk(3, 40));
        var rec = new Recorder { Segments = new List<RaySeg>() };
        var origin = new Double3(-60, 8, 30);
        var dir = new Double3(60, -8 + 10 * tilt, -30 - 5);
        var start = new RayState3(origin, dir * (1 / dir.Length()));
        GeodesicResult r = t.AdvanceScene(start, ref rec);
        Assert.True(r.HitDisk, $"ray ended {r.Transport.Termination}");
        Assert.Equal(r.DiskPoint, rec.Segments[^1].B);

        // On the plane: the Illinois bracket ends under 1e-13 of the step in θ, so |z| ≤ |dz/dθ|·1e-13 with |dz/dθ| at most
        // the step's chord (≤ r ≈ 70 M under maxStepFractionOfRadius = 1), ~1e-11, whatever the interpolant's accuracy:
        // the point is a root of the interpolant. Bound 1e-9 as for DOPRI5. Measured ≤ 1.9e-15.
        double offPlane = Math.Abs(r.DiskPoint.Z);
        Assert.True(offPlane < 1e-9, $"crossing at z = {offPlane:E2}");
        // DiskRadius is the orbital radius of that same interpolated state: equal to rounding (measured exactly equal).
        double radiusMismatch = Math.Abs(m.RadiusAt(r.DiskPoint.X, r.DiskPoint.Y, r.DiskPoint.Z) - r.DiskRadius);
        Assert.True(radiusMismatch < 1e-12, $"DiskRadius off RadiusAt by {radiusMismatch:E2}");

        // On the ray? The reference: the same launch state under DOPRI5 at tol 1e-13 (dense output of its own order).
        RayState4 launch = t.LaunchFromScene(in start);
        double lambdaHit = r.Final.Lambda; // λ is interpolated exactly (dλ/dλ = 1 has no curvature term)
        RayState4 sameLambda = Reference(m, launch, s => s.Lambda >= lambdaHit, s => s.Lambda - lambdaHit);
        RayState4 trueCrossing = Reference(m, launch, s => s.X[3] <= 0, s => s.X[3]);
        double offRay = Distance(in r.Final, in sameLambda);
        double crossingShift = (r.DiskPoint - new Double3(trueCrossing.X[1], trueCrossing.X[2], trueCrossing.X[3])).Length();

        // The crossing step itself (identical with or without the disk until it ends the ray): its ends, by re-running the
        // transport for N − 1 and N steps without the disk.
        RayState4 y0 = StateAfter(m, launch, r.Transport.Steps - 1), y1 = StateAfter(m, launch, r.Transport.Steps);
        double h = y1.Lambda - y0.Lambda, theta = (lambdaHit - y0.Lambda) / h;
        double endError = Math.Max(Distance(in y0, Reference(m, launch, s => s.Lambda >= y0.Lambda, s => s.Lambda - y0.Lambda)),
            Distance(in y1, Reference(m, launch, s => s.Lambda >= y1.Lambda, s => s.Lambda - y1.Lambda)));
        // The start-slope quadratic q matches x(0), x′(0) and x(h), so x − q = x‴(ξ)/6·t²(t − h): at fraction θ its error is
        // |x‴| h³ θ²(1 − θ)/6 (at most (2/81)h³|x‴|, at θ = 2/3), plus the step ends' own error. |x‴| = |d(dk/dλ)/dλ| by a
        // central difference along the reference state; ×1.5 for its variation over a step of h ≈ 0.3 M at r ≈ 9 M.
        double jerk = Jerk(m, in sameLambda);
        double predicted = 1.5 * jerk * h * h * h * theta * theta * (1 - theta) / 6 + endError;
        _out.WriteLine($"a = {spin}, tilt {tilt}: |z| {offPlane:E2}, |r − RadiusAt| {radiusMismatch:E2}; crossing step h = {h:F4} " +
            $"at θ = {theta:F3}, |x‴| = {jerk:E2}; off the ray at equal λ {offRay:E2} (predicted ≤ {predicted:E2}, step ends " +
            $"{endError:E2}); in-plane distance to the true crossing {crossingShift:E2} (DiskRadius {r.DiskRadius:R} vs " +
            $"{m.RadiusAt(trueCrossing.X[1], trueCrossing.X[2], trueCrossing.X[3]):R}); {r.Transport.Steps} steps");
        // Measured: off the ray 1.2e-6 … 1.9e-6 M, within 1 % of the leading term |x‴|h³θ²(1 − θ)/6 (h ≈ 0.27–0.29, θ ≈ 0.35–0.38,
        // |x‴| ≈ 4–5e-3), while the step ends are good to 6–9e-9: the quadratic interpolant, not RKF45's steps, sets where
        // an RKF45 ray meets the disk (DOPRI5's own-order dense output puts it within 1e-9). In-plane: 1.6e-6 … 2.4e-6 M.
        Assert.True(offRay <= predicted, $"interpolated crossing state off the ray by {offRay:E2}, predicted ≤ {predicted:E2}");
        // The in-plane shift is that error over the sine of the incidence angle (≈ 0.5 here): bound 3× the prediction.
        Assert.True(crossingShift <= 3 * predicted, $"crossing {crossingShift:E2} from the true one, predicted ≤ {3 * predicted:E2}");
    }

    private static RayState4 Reference(KerrSchildMetric m, RayState4 launch, Func<RayState4, bool> stop, Func<RayState4, double> at) =>
        GeodesicTestKit.Integrate(m, launch, 1e-13, stop, out _, eventValue: at);

    private static RayState4 StateAfter(KerrSchildMetric m, RayState4 launch, int steps)
    {
        var t = new GeodesicTransport<KerrSchildMetric, RungeKuttaFehlberg45<RayState4>>(m,
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 200, maxStepFractionOfRadius: 1.0, maxSteps: steps));
        var rec = new Recorder { Segments = new List<RaySeg>() };
        return t.Advance(in launch, ref rec).Final;
    }

    /// <summary>Largest spatial-position difference of two states.</summary>
    private static double Distance(in RayState4 a, in RayState4 b) =>
        Math.Max(Math.Abs(a.X[1] - b.X[1]), Math.Max(Math.Abs(a.X[2] - b.X[2]), Math.Abs(a.X[3] - b.X[3])));

    /// <summary>|d³x/dλ³| (spatial max-norm): the λ-derivative of the acceleration along (k, a), by a central difference.</summary>
    private static double Jerk(KerrSchildMetric m, in RayState4 s)
    {
        const double d = 1e-4;
        Vector4d a = m.GeodesicAcceleration(in s.X, in s.K);
        Vector4d ap = m.GeodesicAcceleration(Vector4d.AddScaled(in s.X, in s.K, d), Vector4d.AddScaled(in s.K, in a, d));
        Vector4d am = m.GeodesicAcceleration(Vector4d.AddScaled(in s.X, in s.K, -d), Vector4d.AddScaled(in s.K, in a, -d));
        double j = 0;
        for (int i = 1; i < 4; i++) j = Math.Max(j, Math.Abs(ap[i] - am[i]) / (2 * d));
        return j;
    }
}
