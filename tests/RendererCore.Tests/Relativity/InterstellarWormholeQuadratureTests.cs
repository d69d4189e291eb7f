using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The Interstellar wormhole (James, von Tunzelmann, Franklin &amp; Thorne, Am. J. Phys. 83, 486 (2015)): equatorial null
/// rays integrated through <see cref="MorrisThorneMetric{TProfile}"/> against quadrature of the orbit equation.
/// </summary>
/// <remarks>
/// With Φ = 0, E = −p_t = 1 and b = p_φ, the null condition gives (dℓ/dλ)² = 1 − b²/r² and dφ/dλ = b/r², so
/// dφ/dℓ = b/(r √(r² − b²)). The shape is the paper's eq. (5) in its integral form,
/// r(ℓ) = ρ + (2/π)∫₀^{|ℓ|−a} atan(2ξ/(πM)) dξ outside the cylinder |ℓ| ≤ a (r = ρ inside), which with
/// ∫atan(cξ)dξ = ξ atan(cξ) − ln(1 + c²ξ²)/(2c) is r = ρ + M(x atan x − ½ ln(1 + x²)), x = 2(|ℓ| − a)/(πM), and
/// dr/dℓ = sign(ℓ)(2/π) atan x by the fundamental theorem of calculus. The test evaluates its own r(ℓ) from that
/// derivation (and checks it against the integral form by quadrature), never the profile under test.
/// </remarks>
public class InterstellarWormholeQuadratureTests
{
    private readonly ITestOutputHelper _out;
    public InterstellarWormholeQuadratureTests(ITestOutputHelper output) { _out = output; }

    private const double Rho = 1, HalfLength = 0.5, Lensing = 0.3;
    private static readonly MorrisThorneMetric<InterstellarProfile> Wormhole = new(new InterstellarProfile(Rho, HalfLength, Lensing));

    private static double X(double l) => 2 * (Math.Abs(l) - HalfLength) / (Math.PI * Lensing);

    /// <summary>Areal radius from the closed form derived above.</summary>
    private static double R(double l)
    {
        if (Math.Abs(l) <= HalfLength) return Rho;
        double x = X(l);
        return Rho + Lensing * (x * Math.Atan(x) - 0.5 * Math.Log(1 + x * x));
    }

    /// <summary>dr/d|ℓ| outside the cylinder.</summary>
    private static double Slope(double l) => Math.Abs(l) <= HalfLength ? 0 : 2 / Math.PI * Math.Atan(X(l));

    private static double DphiDl(double l, double b)
    {
        double r = R(l);
        return b / (r * Math.Sqrt(r * r - b * b));
    }

    [Fact]
    public void RadiusOracleMatchesThePapersIntegralForm()
    {
        // Guards the oracle: the closed form against direct quadrature of eq. (5)'s integrand, on both sides.
        foreach (double l in new[] { 0.3, 0.5, 0.8, 2.0, 7.5, -3.0, -25.0 })
        {
            double outside = Math.Max(0, Math.Abs(l) - HalfLength);
            double integral = Rho + 2 / Math.PI * GeodesicTestKit.Integrate(xi => Math.Atan(2 * xi / (Math.PI * Lensing)), 0, outside, 1e-14);
            // Simpson at 1e-14 absolute on a smooth integrand, closed form to rounding: 1e-12 is ample.
            Assert.True(Math.Abs(R(l) - integral) < 1e-12, $"ℓ = {l}: closed {R(l):R} vs quadrature {integral:R}");
        }
    }

    /// <summary>Ingoing equatorial null ray at ℓ₀ with E = 1 and p_φ = b.</summary>
    private static RayState4 Ingoing(double l0, double b)
    {
        var x = new Vector4d(0, l0, Math.PI / 2, 0);
        double r = R(l0);
        Wormhole.InverseMetric(in x, out Metric4 inv);
        return new RayState4(in x, inv.Apply(new Vector4d(-1, -Math.Sqrt(1 - b * b / (r * r)), 0, b)));
    }

    /// <summary>
    /// b &gt; ρ: the ray turns where r(ℓ_t) = b (ℓ_t &gt; a, on the smooth outer part) and leaves on its own side.
    /// Δφ = ∫_{ℓ_t}^{ℓ₀} + ∫_{ℓ_t}^{ℓ₁} dφ/dℓ dℓ; the integrand's 1/√(ℓ − ℓ_t) endpoint singularity is removed by
    /// ℓ = ℓ_t + s², dℓ = 2s ds, with the s → 0 limit 2b/(b√(2b r′(ℓ_t))) = √(2/(b r′(ℓ_t))) from r² − b² ≈ 2b r′ s².
    /// </summary>
    [Theory]
    [InlineData(1.02)]  // turns just outside the cylinder, r′(ℓ_t) ≈ 0.2: the strongest bending
    [InlineData(1.6)]
    [InlineData(5.0)]
    public void TurningRaySweepsTheQuadratureAzimuth(double b)
    {
        const double l0 = 30, l1 = 12;
        RayState4 end = GeodesicTestKit.Integrate(Wormhole, Ingoing(l0, b), 1e-11, s => s.K[1] > 0 && s.X[1] >= l1,
            out int steps, eventValue: s => s.X[1] - l1);
        double sweep = end.X[3];

        double lt = TurningPoint(b), slope = Slope(lt);
        double Leg(double l) => GeodesicTestKit.Integrate(s =>
            {
                if (s == 0) return Math.Sqrt(2 / (b * slope));
                double rise = Rise(lt, s * s), r = b + rise;
                return 2 * s * b / (r * Math.Sqrt(rise * (r + b)));
            }, 0, Math.Sqrt(l - lt), 1e-13);
        double exact = Leg(l0) + Leg(l1);
        _out.WriteLine($"b = {b}: ℓ_t = {lt:R}, swept {sweep:R}, quadrature {exact:R}, diff {Math.Abs(sweep - exact):E2}, {steps} steps");
        Assert.True(end.X[1] > 0, "a turning ray stays on its side");
        // DOPRI5 at tol 1e-11, as in the Ellis tests (which measured 6e-11…1.2e-8, worst near the throat's unstable
        // circular orbit, whose neighbourhood amplifies step errors); the quadrature is good to ~1e-12. Measured here:
        // 3.8e-9 (b = 1.02, turning 0.17 outside the cylinder, 5.6 rad swept), 7.4e-11 (1.6), 1.1e-11 (5). The b = 1.02 error
        // is the integrator's: it falls to 3.5e-10 at tol 1e-12 and 3.5e-11 at 1e-13. Bound 2e-8 (5× the worst), far below
        // the ~1e-3 that a 1e-3 error in r(ℓ) or r′ would give.
        Assert.True(Math.Abs(sweep - exact) < 2e-8, $"swept {sweep:R} vs quadrature {exact:R}");
    }

    /// <summary>
    /// r(ℓ_t + u) − r(ℓ_t) without cancellation: for small u, 5-point Gauss–Legendre of r′ (smooth on the outer part,
    /// derivative scale 2/(πM) ≈ 2, so the rule is exact to rounding for u ≤ 10⁻²). The plain difference there would
    /// carry an absolute rounding error ~10⁻¹⁶ against a rise ~r′u, noise that stops adaptive quadrature converging.
    /// Using r(ℓ_t) for b moves the integral by ~|r(ℓ_t) − b|·∂Δφ/∂b ≈ 10⁻¹⁵.
    /// </summary>
    private static double Rise(double lt, double u)
    {
        if (u > 1e-2) return R(lt + u) - R(lt);
        ReadOnlySpan<double> nodes = [-0.9061798459386640, -0.5384693101056831, 0, 0.5384693101056831, 0.9061798459386640];
        ReadOnlySpan<double> weights = [0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891];
        double sum = 0;
        for (int i = 0; i < 5; i++) sum += weights[i] * Slope(lt + 0.5 * u * (1 + nodes[i]));
        return 0.5 * u * sum;
    }

    /// <summary>ℓ_t &gt; a with r(ℓ_t) = b, by bisection on the increasing r (to the last bit).</summary>
    private static double TurningPoint(double b)
    {
        double lo = HalfLength, hi = HalfLength + 1;
        while (R(hi) < b) hi *= 2;
        for (int i = 0; i < 200 && hi - lo > 0; i++)
        {
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            if (R(mid) < b) lo = mid; else hi = mid;
        }
        return hi;
    }

    /// <summary>
    /// b &lt; ρ: no turning point; the ray runs through the throat from ℓ₀ &gt; 0 to ℓ₁ &lt; 0. The integrand is smooth
    /// except for kinks (r″ jumps) at ℓ = ±a, so the quadrature is split there, and on the cylinder it is the constant
    /// b/(ρ√(ρ² − b²)) (a helix on the cylinder: its 2a of length contribute exactly 2a times that).
    /// </summary>
    [Theory]
    [InlineData(0.6)]
    [InlineData(0.95)]  // ≈ 3 rad wound on the cylinder alone
    public void ThroatCrossingRaySweepsTheQuadratureAzimuth(double b)
    {
        const double l0 = 30, l1 = -12;
        double cylinder = 2 * HalfLength * b / (Rho * Math.Sqrt(Rho * Rho - b * b));
        double exact = GeodesicTestKit.Integrate(l => DphiDl(l, b), HalfLength, l0, 1e-13) + cylinder
            + GeodesicTestKit.Integrate(l => DphiDl(l, b), l1, -HalfLength, 1e-13);
        double[] error = new double[2];
        double[] tolerances = [1e-13, 1e-11];
        for (int i = 0; i < 2; i++)
        {
            RayState4 end = GeodesicTestKit.Integrate(Wormhole, Ingoing(l0, b), tolerances[i], s => s.X[1] <= l1,
                out int steps, eventValue: s => s.X[1] - l1);
            Wormhole.ToScene(in end.X, out int side);
            Assert.Equal(-1, side);
            error[i] = Math.Abs(end.X[3] - exact);
            _out.WriteLine($"b = {b}, tol {tolerances[i]:E0}: swept {end.X[3]:R}, quadrature {exact:R} (cylinder {cylinder:R}), " +
                $"diff {error[i]:E2}, {steps} steps");
        }
        // This ray steps across the two kinks at ℓ = ±a, where r″ jumps by 4/(π²M) = 1.35. An embedded pair's error
        // estimate is only asymptotically right for smooth right-hand sides, so there the global error is far above the
        // tolerance, and erratic in it (b = 0.6: 1.5e-8, 5.6e-9, 3.7e-8, 1.5e-9, 2.4e-11 at tol 1e-9 … 1e-13; b = 0.95:
        // 1.6e-9 at 1e-11). At tol 1e-13 the integration matches the quadrature closely (measured 2.4e-11 at b = 0.6, 3.9e-11 at 0.95):
        // bound 1e-9. At the renderer-like tol 1e-11 the bound 3e-7 (8× the worst measured) records what the kink costs.
        Assert.True(error[0] < 1e-9, $"tol 1e-13: swept azimuth off the quadrature by {error[0]:E2}");
        Assert.True(error[1] < 3e-7, $"tol 1e-11: swept azimuth off the quadrature by {error[1]:E2}");
    }
}
