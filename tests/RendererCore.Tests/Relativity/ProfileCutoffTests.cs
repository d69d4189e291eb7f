using System;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The deflection a mouth's cut-off radius costs (<see cref="ProfileCutoff.TailSweep{TProfile}"/>) against closed forms:
/// Ellis r² = ℓ² + a² gives dℓ = r dr/√(r² − a²), so one leg's tail is
/// ∫_R^∞ b dr/√((r² − a²)(r² − b²)) − ∫_R^∞ b dr/(r√(r² − b²)) = (b/c) F(asin(c/R), d/c) − asin(b/R) with c = max(a, b),
/// d = min(a, b) (Gradshteyn–Ryzhik 3.152.1 after t = c/sin ψ; the integrand is symmetric in a and b).
/// </summary>
public class ProfileCutoffTests
{
    private readonly ITestOutputHelper _out;
    public ProfileCutoffTests(ITestOutputHelper output) { _out = output; }

    private static double EllisTail(double a, double b, double R)
    {
        double c = Math.Max(a, b), d = Math.Min(a, b);
        return b / c * GeodesicTestKit.EllipticF(Math.Asin(c / R), d / c) - Math.Asin(b / R);
    }

    [Theory]
    [InlineData(0.5, 2.0)]
    [InlineData(0.5, 10.0)]
    [InlineData(1.5, 3.0)]   // b > a: the ray never reaches the throat, only the tail matters
    [InlineData(0.9, 50.0)]
    public void EllisTailMatchesTheEllipticIntegral(double b, double R)
    {
        var ellis = new EllisProfile(1);
        double tail = ProfileCutoff.TailSweep(in ellis, b, R), exact = EllisTail(1, b, R);
        _out.WriteLine($"b = {b}, R = {R}: quadrature {tail:R}, elliptic {exact:R}, rel diff {Math.Abs(tail / exact - 1):E2}; leading b/(6R³) = {b / (6 * R * R * R):E3}");
        // The difference of two O(1) terms: the oracle carries ~1e-16/δ relative rounding (δ = 1e-6 at R = 50: 1e-10); the
        // Gauss rule is at rounding. Measured ≤ 4e-11 relative. Bound 1e-8 relative.
        Assert.True(Math.Abs(tail / exact - 1) < 1e-8, $"tail {tail:R} vs {exact:R}");
    }

    [Fact]
    public void InterstellarTailFallsLikeMbOverTwoRSquared()
    {
        // 1 − r′ = (2/π) atan(1/x) ≈ πM/(2(|ℓ| − a)) · 2/π = M/(|ℓ| − a), and |ℓ| − a ≈ r + M ln r + …, so one leg's tail is
        // bM/(2R²)·(1 + O(ln R / R)): the ratio tends to 1 and its distance from 1 shrinks about like ln R/R.
        var profile = new InterstellarProfile(1, 0.5, 0.3);
        double previous = double.NaN;
        foreach (double R in new[] { 100.0, 1000.0, 10000.0 })
        {
            double ratio = ProfileCutoff.TailSweep(in profile, 0.5, R) / (0.5 * 0.3 / (2 * R * R));
            _out.WriteLine($"R = {R}: tail / (bM/2R²) = {ratio:R}");
            if (!double.IsNaN(previous)) Assert.True(Math.Abs(ratio - 1) < Math.Abs(previous - 1) * 0.5, $"R = {R}: ratio {ratio} not closing in on 1");
            previous = ratio;
        }
        // At R = 10⁴ the next order is ~M ln R/R ≈ 3e-4; measured within 2e-3. Bound 1e-2.
        Assert.True(Math.Abs(previous - 1) < 1e-2, $"ratio {previous}");
    }

    [Fact]
    public void CompactFlareHasNoTailOutsideItsSupport()
    {
        var profile = new CompactFlareProfile(1, 0.4, 1.5);
        // |r′| = 1 exactly beyond the support, so every integrand value is exactly 0.
        Assert.Equal(0.0, ProfileCutoff.TailSweep(in profile, 0.5, profile.MouthRadius));
        Assert.Equal(0.0, ProfileCutoff.TailSweep(in profile, 1.2, 5));
        // Inside the flare the tail is not 0: the function sees the profile (guards against a vacuous zero).
        Assert.True(ProfileCutoff.TailSweep(in profile, 0.5, 1.2) > 1e-3);
    }

    [Fact]
    public void TableOfCutoffDeflections()
    {
        // The documented table (docs/RELATIVITY.md): the deflection error 2δ of a ray glued at R, for unit throats.
        var ellis = new EllisProfile(1);
        var interstellar = new InterstellarProfile(1, 0.5, 0.3);
        foreach (double R in new[] { 5.0, 10.0, 20.0, 50.0, 100.0 })
        {
            double e = 2 * ProfileCutoff.TailSweep(in ellis, 0.5, R), i = 2 * ProfileCutoff.TailSweep(in interstellar, 0.5, R);
            _out.WriteLine($"R = {R}: Ellis 2δ = {e:E3} (b/(3R³) = {0.5 / (3 * R * R * R):E3}), Interstellar 2δ = {i:E3} (bM/R² = {0.5 * 0.3 / (R * R):E3})");
            Assert.True(e > 0 && i > 0 && i > e, "both tails bend light; the Interstellar one (∝ 1/R²) more than Ellis (∝ 1/R³)");
        }
    }
}
