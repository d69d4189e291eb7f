using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// Ellis wormhole r² = ℓ² + a² (a = 1), equatorial null rays with b = L/E. Turning rays (b &gt; a) sweep
/// Δφ = ∫ du/√((1 − u²)(1 − k²u²)) twice over u = b/r ∈ [u_s, 1], k = a/b; to infinity that is 2K(k), so the
/// deflection is α = 2K(k) − π. From r_s and back, Δφ = 2K(k) − 2F(asin u_s, k).
/// </summary>
public class WormholeGeodesicTests
{
    private readonly ITestOutputHelper _out;
    public WormholeGeodesicTests(ITestOutputHelper output) { _out = output; }

    private const double Throat = 1, Start = 200;
    private static readonly MorrisThorneMetric<EllisProfile> Ellis = new(new EllisProfile(Throat));

    private static RayState4 Ingoing<TProfile>(MorrisThorneMetric<TProfile> m, double l0, double b)
        where TProfile : struct, IWormholeProfile
    {
        var x = new Vector4d(0, l0, Math.PI / 2, 0);
        double r = m.Profile.Radius(l0, out _);
        m.InverseMetric(in x, out Metric4 inv);
        var p = new Vector4d(-1, -Math.Sqrt(1 - b * b / (r * r)), 0, b);
        return new RayState4(in x, inv.Apply(in p));
    }

    [Theory]
    [InlineData(1.05)]
    [InlineData(1.5)]
    [InlineData(3.0)]
    [InlineData(20.0)]
    public void TurningRaysMatchTheEllipticIntegral(double b)
    {
        RayState4 end = GeodesicTestKit.Integrate(Ellis, Ingoing(Ellis, Start, b), 1e-11,
            s => s.K[1] > 0 && s.X[1] >= Start, out int steps, eventValue: s => s.X[1] - Start);
        double k = Throat / b, us = b / Math.Sqrt(Start * Start + Throat * Throat);
        double exact = 2 * GeodesicTestKit.EllipticK(k) - 2 * GeodesicTestKit.EllipticF(Math.Asin(us), k);
        double sweep = end.X[3];
        _out.WriteLine($"b = {b}: swept {sweep:R}, exact {exact:R}, diff {Math.Abs(sweep - exact):E2}, α∞ = {2 * GeodesicTestKit.EllipticK(k) - Math.PI:R}, {steps} steps");
        Assert.True(end.X[1] > 0, "a turning ray stays on its side");
        // DOPRI5 tol 1e-11. Near the throat's unstable circular orbit (b → a, K's log singularity) small errors
        // in the orbit are amplified: measured 1.2e-8 at b = 1.05, 6e-10 at 1.5, ≤ 6e-11 beyond. The error is the
        // integrator's (at tol 1e-13 it falls 100×, to 1.1e-10, so the oracle is far better). Bound 5e-8.
        Assert.True(Math.Abs(sweep - exact) < 5e-8, $"swept {sweep:R} vs {exact:R}");
    }

    [Fact]
    public void EllipticKByAgmMatchesQuadrature()
    {
        // The oracle's own check: AGM vs direct quadrature of ∫₀^{π/2} dθ/√(1 − k² sin²θ).
        foreach (double k in new[] { 0.1, 0.5, 0.9, 0.99 })
            Assert.Equal(GeodesicTestKit.EllipticF(Math.PI / 2, k), GeodesicTestKit.EllipticK(k), 1e-12);
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(0.5)]
    [InlineData(0.95)]
    public void RaysInsideTheThroatCrossToTheOtherSide(double b)
    {
        // No turning point for b < a: ℓ runs from +Start to −Start. Swept azimuth oracle:
        // Δφ = 2∫₀^Start b dℓ / (√(ℓ² + a²) √(ℓ² + a² − b²)).
        RayState4 end = GeodesicTestKit.Integrate(Ellis, Ingoing(Ellis, Start, b), 1e-11,
            s => s.X[1] <= -Start, out _, eventValue: s => s.X[1] + Start);
        Ellis.ToScene(in end.X, out int side);
        Assert.Equal(-1, side);
        Assert.True(end.X[1] < 0);
        double exact = b == 0 ? 0 : 2 * GeodesicTestKit.Integrate(
            l => b / (Math.Sqrt(l * l + Throat * Throat) * Math.Sqrt(l * l + Throat * Throat - b * b)), 0, Start, 1e-14);
        _out.WriteLine($"b = {b}: swept {end.X[3]:R}, exact {exact:R}");
        // Tol 1e-11: measured 2.8e-9 at b = 0.5 and 1.6e-8 at b = 0.95 (close to the throat orbit, as above;
        // 1.4e-10 at tol 1e-13). Bound 5e-8.
        Assert.True(Math.Abs(end.X[3] - exact) < 5e-8, $"swept {end.X[3]:R} vs {exact:R}");
    }

    [Fact]
    public void InterstellarWormholeRayThroughTheThroatComesOutOnTheOtherSide()
    {
        // ρ = 1, a = 0.5, M = 0.2 (cylinder |ℓ| ≤ 0.5): a radial-ish ray b = 0.3 < ρ must traverse. The r'' kink
        // at |ℓ| = a only costs step rejections. Energy E = −p_t is exact for this static metric: check drift.
        var m = new MorrisThorneMetric<InterstellarProfile>(new InterstellarProfile(1, 0.5, 0.2));
        RayState4 start = Ingoing(m, 50, 0.3);
        RayState4 end = GeodesicTestKit.Integrate(m, start, 1e-10, s => s.X[1] <= -50, out _);
        Double3 scene = m.ToScene(in end.X, out int side);
        Assert.Equal(-1, side);
        Assert.True(scene.Length() >= 50 - 1e-6);
        FirstIntegrals f0 = FirstIntegrals.Of(m, start), f1 = FirstIntegrals.Of(m, end);
        // DOPRI5 tol 1e-10 over the crossing: E and L drift ≲ 1e-9 (bound), g(k,k) likewise.
        Assert.Equal(f0.Energy, f1.Energy, 1e-8);
        Assert.Equal(f0.AngularMomentumZ, f1.AngularMomentumZ, 1e-8);
        Assert.True(Math.Abs(f1.NullNorm) < 1e-8);
    }
}
