using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>Observer tetrads against their definitions, and the frequency ratios they give against closed forms.</summary>
public class ObserverTetradTests
{
    private static readonly KerrSchildMetric Kerr = new(1, 0.9);

    [Theory]
    [InlineData(ObserverKind.Static, 10.0, 0.0, 3.0)]
    [InlineData(ObserverKind.Zamo, 2.2, 0.4, 0.3)]    // inside the ergosphere (r_ergo = 2 at the equator... here z > 0, r ≈ 2.3)
    [InlineData(ObserverKind.Circular, 8.0, 0.0, 0.0)]
    [InlineData(ObserverKind.Zamo, 0.0, 0.01, 6.0)]   // θ < 0.1°: near the axis, where spherical charts fail
    public void TetradIsOrthonormal(ObserverKind kind, double x, double y, double z)
    {
        var p = new Vector4d(0, x, y, z);
        var t = ObserverTetrad.Build(in Kerr, in p, kind, new Double3(-1, 0.1, 0), new Double3(0, 0, 1));
        Kerr.Metric(in p, out Metric4 g);
        Vector4d[] e = [t.U, t.Right, t.Up, t.Forward];
        // Gram–Schmidt in double on O(1) components: orthonormal to rounding (1e-12 leaves a 10⁴ margin).
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++)
                Assert.True(Math.Abs(g.Dot(in e[a], in e[b]) - (a == b ? (a == 0 ? -1 : 1) : 0)) < 1e-12, $"g(e{a}, e{b}) = {g.Dot(in e[a], in e[b])}");
        Assert.True(t.U[0] > 0, "observer must be future-directed");
        if (kind == ObserverKind.Zamo)
        {
            Vector4d xiPhi = Kerr.AxialKillingVector(in p);
            Assert.True(Math.Abs(g.Dot(in t.U, in xiPhi)) < 1e-12, "ZAMO has zero angular momentum u·ξ_φ");
        }
    }

    [Fact]
    public void StaticObserverInsideTheErgosphereIsRefused()
    {
        var p = new Vector4d(0, 1.95, 0, 0); // equatorial ergosurface of a = 0.9 is r = 2: BL r ≈ 1.73 < 2
        Assert.Throws<InvalidOperationException>(() =>
            ObserverTetrad.Build(in Kerr, in p, ObserverKind.Static, new Double3(-1, 0, 0), new Double3(0, 0, 1)));
    }

    /// <summary>
    /// A static observer on the spin axis at z = R looks down onto the disk. Rays reaching the axis have L_z = 0, so the
    /// Keplerian emitter's ν_emit = E·u^t, the observer's ν_obs = E/√(−g_tt(R)), so g = 1/(√(−g_tt(R)) u^t(r)) with
    /// u^t = (r^{3/2} + a)/(r^{3/4} √(r^{3/2} − 3√r + 2a)) (M = 1) and −g_tt on the axis = 1 − 2R/(R² + a²).
    /// The sky seen from there: g_∞ = 1/√(−g_tt(R)).
    /// </summary>
    [Theory]
    [InlineData(0.9, 0.2)]
    [InlineData(0.0, 0.35)]
    public void FaceOnDiskRedshiftMatchesClosedForm(double spin, double polarAngle)
    {
        var m = new KerrSchildMetric(1, spin);
        const double R = 40;
        var launch = new TetradLaunch(ObserverKind.Static, 0, new Double3(0, 0, R), new Double3(1, 0, 0), new Double3(0, 1, 0), new Double3(0, 0, -1));
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(m, new GeodesicSettings(tolerance: 1e-11, escapeRadius: 500),
            launch, new ThinDisk(2, 30));
        var dir = launch.ToWorld(new Double3(Math.Sin(polarAngle), 0, Math.Cos(polarAngle)));
        var sink = new NullSinkForTest();
        GeodesicResult r = t.AdvanceScene(new RayState3(launch.Origin, dir), ref sink);
        Assert.True(r.HitDisk, $"ray ended {r.Transport.Termination}");
        double rr = r.DiskRadius, a = spin;
        double ut = (Math.Pow(rr, 1.5) + a) / (Math.Pow(rr, 0.75) * Math.Sqrt(Math.Pow(rr, 1.5) - 3 * Math.Sqrt(rr) + 2 * a));
        double gtt = 1 - 2 * R / (R * R + a * a);
        double expected = 1 / (Math.Sqrt(gtt) * ut);
        // DOPRI5 at 1e-11 and the bracketing root finder locate the crossing to ~1e-9; g is smooth in r, so 1e-7 is generous.
        Assert.True(Math.Abs(r.DiskFrequencyRatio - expected) < 1e-7, $"r = {rr}: g = {r.DiskFrequencyRatio}, closed form {expected}");

        var up = launch.ToWorld(new Double3(0, 0, -1)); // straight up the axis, away from the hole
        GeodesicResult sky = t.AdvanceScene(new RayState3(launch.Origin, up), ref sink);
        Assert.Equal(TerminationCode.Escaped, sky.Transport.Termination);
        Assert.True(Math.Abs(sky.InfinityFrequencyRatio - 1 / Math.Sqrt(gtt)) < 1e-10, $"g_inf = {sky.InfinityFrequencyRatio}");
    }

    /// <summary>
    /// Aberration: a circular-orbit observer in Schwarzschild moving with speed v = √(M/(r − 2M)) relative to the static
    /// one. A photon that the static observer sees arriving head-on from the direction of motion, the moving observer
    /// sees with ν_moving/ν_static = γ(1 + v) (relativistic Doppler), whatever the direction it arrives in.
    /// </summary>
    [Fact]
    public void CircularObserverSeesTheDopplerShiftOfItsOrbitalSpeed()
    {
        var m = KerrSchildMetric.Schwarzschild(1);
        const double r = 10;
        var x = new Vector4d(0, r, 0, 0);
        var s = ObserverTetrad.Build(in m, in x, ObserverKind.Static, new Double3(0, 1, 0), new Double3(0, 0, 1));
        var c = ObserverTetrad.Build(in m, in x, ObserverKind.Circular, new Double3(0, 1, 0), new Double3(0, 0, 1));
        m.Metric(in x, out Metric4 g);
        Vector4d k = s.Momentum(new Double3(0, 0, 1)); // traced back along +y = the orbit's direction of motion
        double ratio = g.Dot(in k, in c.U) / g.Dot(in k, in s.U);
        double v = Math.Sqrt(1 / (r - 2)), gamma = 1 / Math.Sqrt(1 - v * v);
        Assert.True(Math.Abs(ratio - gamma * (1 + v)) < 1e-12, $"ratio {ratio}, Doppler {gamma * (1 + v)}");
    }

    private struct NullSinkForTest : ISegmentSink
    {
        public readonly bool Accept(in RaySeg segment) => true;
    }
}
