using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// Kerr in Boyer–Lindquist time with Cartesian spatial axes (the chart `KerrBL` integrates in): the same tensor as
/// spherical BL, regular on the spin axis, and rays over the pole that spherical BL blows up on integrated correctly.
/// </summary>
public class CartesianBoyerLindquistKerrTests(ITestOutputHelper output)
{
    private const double M = 1;

    [Theory]
    [InlineData(0.9)]
    [InlineData(0.999)]
    public void PullsBackToSphericalBoyerLindquist(double spin)
    {
        // Oracle: the spherical struct's closed forms; J = ∂X/∂(r, θ, φ) is the embedding's (KerrChartMap, test-side).
        var cart = new CartesianBoyerLindquistKerrMetric(M, spin);
        var sph = new BoyerLindquistKerrMetric(M, spin);
        foreach (var b in new[] { new Vector4d(0, 6.03, Math.PI / 2, 0), new Vector4d(0, 2.1, 1.2, 4.0), new Vector4d(0, 30, 0.05, -1),
                     new Vector4d(0, 3.3, 3.0, 2.2), new Vector4d(0, 700, 2.6, 1.0) })
        {
            double[,] j = KerrChartMap.CartesianJacobian(in b);
            cart.Metric(KerrChartMap.ToCartesian(in b), out Metric4 gc);
            sph.Metric(in b, out Metric4 gs);
            for (int m = 0; m < 4; m++)
                for (int n = 0; n < 4; n++)
                {
                    double pulled = 0;
                    for (int a = 0; a < 4; a++)
                        for (int c = 0; c < 4; c++) pulled += j[a, m] * gc[a, c] * j[c, n];
                    // Sixteen products per entry, each up to the entry's natural scale √(|g_mm g_nn|) (r² far out): rounding.
                    double scale = Math.Sqrt((1 + Math.Abs(gs[m, m])) * (1 + Math.Abs(gs[n, n])));
                    Assert.True(Math.Abs(pulled - gs[m, n]) < 1e-12 * scale, $"at {b}: (JᵀgJ)[{m},{n}] = {pulled:R} vs g_BL {gs[m, n]:R}");
                }
        }
    }

    [Fact]
    public void TensorsAreFiniteAndContinuousOnTheAxis()
    {
        // Spherical BL divides by sin²θ; this chart must not: on the axis every component of g, g⁻¹ and ∂g is finite and the
        // limit of its neighbours' (points 1e-7 M off the axis differ by O(1e-7) relative: first-order Taylor terms).
        var m = new CartesianBoyerLindquistKerrMetric(M, 0.999);
        foreach (double z in new[] { 6.03, -3.0, 1.6 })
        {
            var on = new Vector4d(0, 0, 0, z);
            var off = new Vector4d(0, 1e-7, -0.6e-7, z);
            m.MetricDerivatives(in on, out Metric4 g0, out Metric4 i0, out MetricDerivative4 d0);
            m.MetricDerivatives(in off, out Metric4 g1, out Metric4 i1, out MetricDerivative4 d1);
            for (int p = 0; p < 10; p++)
            {
                Assert.True(double.IsFinite(g0.C[p]) && double.IsFinite(i0.C[p]), $"g or g⁻¹ slot {p} not finite on the axis at z = {z}");
                Assert.True(Math.Abs(g0.C[p] - g1.C[p]) < 1e-6 * (1 + Math.Abs(g0.C[p])), $"g slot {p} jumps at the axis");
                Assert.True(Math.Abs(i0.C[p] - i1.C[p]) < 1e-6 * (1 + Math.Abs(i0.C[p])), $"g⁻¹ slot {p} jumps at the axis");
                for (int a = 0; a < 4; a++)
                {
                    Assert.True(double.IsFinite(d0[a, p]), $"∂_{a} g slot {p} not finite on the axis");
                    Assert.True(Math.Abs(d0[a, p] - d1[a, p]) < 1e-5 * (1 + Math.Abs(d0[a, p])), $"∂_{a} g slot {p} jumps at the axis");
                }
            }
            // The structured geodesic right-hand side equals −Γkk there too (Γ from the analytic ∂g).
            var k = new Vector4d(1.3, -0.4, 0.7, 0.2);
            m.Christoffel(in on, out Christoffel4 gamma);
            Vector4d direct = m.GeodesicAcceleration(in on, in k), viaGamma = gamma.Acceleration(in k);
            for (int mu = 0; mu < 4; mu++)
                Assert.True(Math.Abs(direct[mu] - viaGamma[mu]) < 1e-10 * (1 + Math.Abs(viaGamma[mu])), $"on-axis acceleration [{mu}] {direct[mu]} vs −Γkk {viaGamma[mu]}");
            // And ∂g on the axis is the finite difference of g there (central, h = 1e-5: truncation ~1e-10).
            MetricDerivative4 fd = MetricTensorTests.FiniteDifference(m, in on);
            for (int a = 0; a < 4; a++)
                for (int p = 0; p < 10; p++)
                    Assert.True(Math.Abs(d0[a, p] - fd[a, p]) < 1e-7 * (1 + Math.Abs(fd[a, p])), $"on-axis ∂_{a} g[{p}] {d0[a, p]} vs FD {fd[a, p]}");
        }
    }

    /// <summary>A ZAMO camera at BL r = 6.03 on the equator of a = 0.999, a b = 0 ray aimed up by atan(dz): it crosses the axis.</summary>
    private static TetradLaunch Camera => new(ObserverKind.Zamo, 0, new Double3(6.03, 0, 0), new Double3(0, 1, 0), new Double3(0, 0, 1), new Double3(-1, 0, 0));

    private static GeodesicSettings Settings => new(tolerance: 1e-8, initialStep: 0.5, maxSteps: 20_000, escapeRadius: 1000, projectEverySteps: 8);

    private struct Sink : ISegmentSink { public readonly bool Accept(in RaySeg s) => true; }

    [Theory]
    [InlineData(0.515)]
    [InlineData(0.520)]
    public void ABlownUpPoleCrossingEndsAsNumericalFailure(double dz)
    {
        // Spherical BL on a b = 0 ray (L_z = 0 to rounding, so the ray grazes the axis where k^φ ~ L_z/sin²θ): before the
        // transport's blow-up check these two ended as "horizon" with max null violation 4e22 and 2e68 and BL r = −8e6 and
        // −8e24 (measured 2026-12-22); a blown-up state must be a numerical failure, never an ordinary end.
        var t = new GeodesicTransport<BoyerLindquistKerrMetric, DormandPrince5<RayState4>>(new BoyerLindquistKerrMetric(M, 0.999), Settings, Camera, default);
        var sink = new Sink();
        GeodesicResult r = t.AdvanceScene(new RayState3(Camera.Origin, new Double3(-1, 0, dz)), ref sink);
        output.WriteLine($"dz {dz}: {r.Transport.Termination}, max null violation {r.Transport.MaxConstraintDrift:E2}, last r {r.Final.X[1]:G4}");
        Assert.Equal(TerminationCode.NumericalFailure, r.Transport.Termination);
    }

    [Theory]
    [InlineData(0.515)]  // captured after passing over the north pole
    [InlineData(0.75)]
    [InlineData(1.0)]    // escapes over the pole to the southern sky
    [InlineData(1.3)]
    public void RaysOverThePoleMatchKerrSchild(double dz)
    {
        // The same physical ray (same event, same momentum through the exact chart maps) in Kerr–Schild, which is regular on
        // the axis in its own way, must end the same: captured in both, or escaping in both to the same BL (θ, φ) at r = 1000;
        // E, L_z and Q must hold along the Cartesian-BL ray.
        const double a = 0.999, endR = 1000, tol = 1e-11;
        var cart = new CartesianBoyerLindquistKerrMetric(M, a);
        var ks = new KerrSchildMetric(M, a);
        var map = new KerrChartMap(M, a);
        var t = new GeodesicTransport<CartesianBoyerLindquistKerrMetric, DormandPrince5<RayState4>>(cart, Settings, Camera, default);
        ObserverTetrad tetrad = t.CameraTetrad;
        var start = new RayState4(in tetrad.Position, tetrad.Momentum(Camera.ToLocal(new Double3(-1, 0, dz)), -1));

        var sink = new Sink();
        TerminationCode rendered = t.Advance(in start, ref sink).Transport.Termination;

        Vector4d bl = KerrChartMap.ToSpherical(in start.X);
        Vector4d kBl = KerrChartMap.Solve(KerrChartMap.CartesianJacobian(in bl), in start.K);
        var ks0 = new RayState4(map.ToKerrSchild(in bl), KerrChartMap.Apply(map.KerrSchildJacobian(in bl), in kBl));

        var i0 = FirstIntegrals.OfKerr(in cart, in start);
        Assert.True(Math.Abs(i0.AngularMomentumZ) < 1e-12 * Math.Abs(i0.Energy), "the ray must have L_z = 0 (it then crosses the axis)");
        double drift = 0, minRho = double.PositiveInfinity;
        bool Stop(RayState4 s, double r) => r <= HorizonStop.Radius(cart.HorizonRadius, HorizonStop.KerrProgradePhotonOrbit(M, a), 0.01)
            || (r >= endR && s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3] > 0);
        RayState4 cEnd = GeodesicTestKit.Integrate(cart, start, tol, s => Stop(s, CartesianBoyerLindquistKerrMetric.RadiusAt(in s.X)), out int cSteps,
            s =>
            {
                double rho = Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2]);
                minRho = Math.Min(minRho, rho);
                // Q's formula divides by sin²θ: skip the few samples on the axis. Below r = 1.5 M a captured ray winds ever faster
                // in BL's φ as Δ → 0 (the chart's horizon singularity, not the pole): there the constants are not what is tested.
                if (rho < 1e-3 * Math.Abs(s.X[3]) || CartesianBoyerLindquistKerrMetric.RadiusAt(in s.X) < 1.5) return;
                var f = FirstIntegrals.OfKerr(in cart, in s);
                drift = Math.Max(drift, Math.Max(Math.Abs(f.Energy - i0.Energy) / Math.Abs(i0.Energy), Math.Abs(f.Carter - i0.Carter) / i0.Carter));
            }, s => CartesianBoyerLindquistKerrMetric.RadiusAt(in s.X) - endR);
        RayState4 kEnd = GeodesicTestKit.Integrate(ks, ks0, tol, s => Stop(s, ks.RadiusAt(s.X[1], s.X[2], s.X[3])), out int kSteps, null,
            s => ks.RadiusAt(s.X[1], s.X[2], s.X[3]) - endR);
        double rc = CartesianBoyerLindquistKerrMetric.RadiusAt(in cEnd.X), rk = ks.RadiusAt(kEnd.X[1], kEnd.X[2], kEnd.X[3]);
        bool cEscaped = rc >= endR * (1 - 1e-9), kEscaped = rk >= endR * (1 - 1e-9);
        output.WriteLine($"dz {dz}: transport {rendered}; Cartesian BL r_end {rc:G6} ({cSteps} steps, closest to the axis {minRho:E1} M), "
            + $"Kerr–Schild r_end {rk:G6} ({kSteps} steps); drift of E, Q {drift:E2}");
        Assert.Equal(kEscaped, cEscaped);
        Assert.Equal(cEscaped ? TerminationCode.Escaped : TerminationCode.Horizon, rendered);
        Assert.True(minRho < 0.05, $"the ray should pass over the pole (closest {minRho} M from the axis)");
        // DOPRI5 at 1e-11 over ~10³ steps: E and Q held to ~1e-10 in the other Kerr charts (ChartComparisonTests); bound 1e-8.
        Assert.True(drift < 1e-8, $"E, Q drift {drift:E2}");
        if (!cEscaped) return;
        Vector4d cb = KerrChartMap.ToSpherical(in cEnd.X);
        double thetaKs = Math.Acos(kEnd.X[3] / rk), phiKs = Math.Atan2(kEnd.X[2], kEnd.X[1]) - Math.Atan2(a, rk) - map.Psi(rk);
        double dTheta = thetaKs - cb[2], dPhi = Math.IEEERemainder(phiKs - cb[3], 2 * Math.PI);
        output.WriteLine($"  end (θ, φ) Cartesian BL ({cb[2]:R}, {cb[3]:R}); Δθ {dTheta:E2}, Δφ {dPhi:E2}");
        // Two independent integrations at 1e-11 (ChartComparisonTests: ≤ 3.4e-11 rad for rays bent at 5–6 M); these graze the
        // photon region of a = 0.999, which amplifies local errors: bound 1e-8 rad.
        Assert.True(Math.Abs(dTheta) < 1e-8 && Math.Abs(dPhi) < 1e-8, $"end angles differ by Δθ {dTheta:E2}, Δφ {dPhi:E2}");
    }
}
