using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The compact-support wormhole: r = ρ on |ℓ| ≤ a, r = ρ + ∫₀^{|ℓ|−a} s(ξ/w) dξ with s(t) = 10t³ − 15t⁴ + 6t⁵ on the
/// flare, flat beyond. The oracle radius here is that integral evaluated by quadrature of s (never the profile's closed
/// form), and the sweep oracle is dφ/dℓ = b/(r√(r² − b²)) (Φ = 0, E = 1, b = p_φ) integrated by quadrature.
/// </summary>
public class CompactFlareProfileTests
{
    private readonly ITestOutputHelper _out;
    public CompactFlareProfileTests(ITestOutputHelper output) { _out = output; }

    internal const double Rho = 1, HalfLength = 0.4, Width = 1.5;
    private static readonly CompactFlareProfile Profile = new(Rho, HalfLength, Width);
    private static readonly MorrisThorneMetric<CompactFlareProfile> Wormhole = new(Profile);

    private static double Smoothstep(double t) => t <= 0 ? 0 : t >= 1 ? 1 : t * t * t * (10 - 15 * t + 6 * t * t);

    /// <summary>Oracle r(ℓ): ρ + ∫₀^{|ℓ|−a} s(ξ/w) dξ by adaptive Simpson (the integrand is a polynomial on the flare, 1 beyond).</summary>
    internal static double OracleRadius(double l)
    {
        double u = Math.Abs(l) - HalfLength;
        if (u <= 0) return Rho;
        double flare = GeodesicTestKit.Integrate(x => Smoothstep(x / Width), 0, Math.Min(u, Width), 1e-15);
        return Rho + flare + Math.Max(0, u - Width);
    }

    [Fact]
    public void RadiusIsTheIntegralOfTheSmoothstepAndExactlyFlatOutside()
    {
        foreach (double l in new[] { 0.0, 0.2, 0.4, 0.5, 0.9, 1.15, 1.6, 1.9, 2.5, 7.0, -0.7, -1.3, -12.0 })
        {
            double r = Profile.Radius(l, out double slope);
            // Simpson at 1e-15 on a degree-5 polynomial: exact to rounding; 1e-13 leaves room for the sum's rounding.
            Assert.True(Math.Abs(r - OracleRadius(l)) < 1e-13, $"ℓ = {l}: r {r:R} vs quadrature {OracleRadius(l):R}");
            Assert.Equal(Math.Sign(l) * Smoothstep((Math.Abs(l) - HalfLength) / Width), slope, 1e-15);
            Assert.True(Math.Abs(ClosedRadius(l) - OracleRadius(l)) < 1e-13, $"ℓ = {l}: the tests' closed form");
        }
        // Beyond the support r = |ℓ| − (a + w/2 − ρ) and dr/dℓ = ±1 exactly: the spatial metric is dr² + r²dΩ².
        foreach (double l in new[] { Profile.SupportLength, 3.0, 100.0, -50.0 })
        {
            double r = Profile.Radius(l, out double slope);
            Assert.Equal(Math.Sign(l), slope);
            Assert.Equal(Math.Abs(l) - (HalfLength + Width / 2 - Rho), r, 1e-14);
        }
        Assert.Equal(Rho + Width / 2, Profile.MouthRadius);
        Assert.Equal(Profile.MouthRadius, Profile.Radius(Profile.SupportLength, out _), 1e-15);
    }

    [Fact]
    public void ProperLengthInvertsTheRadius()
    {
        double worst = 0;
        for (double l = 0; l < 6; l += 0.0371)
        {
            double r = Profile.Radius(l, out _), back = Profile.ProperLength(r);
            // On the cylinder every ℓ ≤ a has r = ρ, and the inverse returns the throat ℓ = 0.
            double expected = l <= HalfLength ? 0 : l;
            // Newton on the flare polynomial: an r rounding of 1e-16 moves ℓ by 1e-16/s(t), and s(t) ~ 10t³ is small just past
            // the cylinder (the first sample there has t = 0.004, s = 7e-7); the ℓ error is printed. Bound 1e-10 for t < 0.05,
            // 1e-13 elsewhere (one ulp of ℓ ~ 1e-15).
            worst = Math.Max(worst, Math.Abs(back - expected));
            double t = (l - HalfLength) / Width;
            Assert.True(Math.Abs(back - expected) < (t > 0 && t < 0.05 ? 1e-10 : 1e-13), $"ℓ = {l}: r = {r:R} → ℓ = {back:R}");
        }
        _out.WriteLine($"worst ℓ error {worst:E2}");
    }

    [Fact]
    public void RadiusBoundsHoldOverSampledIntervals()
    {
        // Brute force: dense samples of r, |r′| and |r″| (r″ = 30t²(1 − t)²/w from differentiating s, independent of the bounds code).
        var rng = new Random(12);
        for (int trial = 0; trial < 400; trial++)
        {
            double lo = rng.NextDouble() * 8 - 4, hi = lo + rng.NextDouble() * 3;
            Profile.RadiusBounds(lo, hi, out double radius, out double slope, out double bend);
            for (int i = 0; i <= 200; i++)
            {
                double l = lo + (hi - lo) * i / 200;
                double r = Profile.Radius(l, out double s), t = Math.Clamp((Math.Abs(l) - HalfLength) / Width, 0, 1);
                double r2 = 30 * t * t * (1 - t) * (1 - t) / Width;
                Assert.True(r <= radius * (1 + 1e-15) && Math.Abs(s) <= slope + 1e-15 && r2 <= bend * (1 + 1e-12) + 1e-15,
                    $"[{lo}, {hi}] at ℓ = {l}: r {r} ≤ {radius}, |r′| {Math.Abs(s)} ≤ {slope}, |r″| {r2} ≤ {bend}");
            }
        }
    }

    private static RayState4 Ingoing(double l0, double b)
    {
        var x = new Vector4d(0, l0, Math.PI / 2, 0);
        double r = Profile.Radius(l0, out _);
        Wormhole.InverseMetric(in x, out Metric4 inv);
        return new RayState4(in x, inv.Apply(new Vector4d(-1, -Math.Sqrt(1 - b * b / (r * r)), 0, b)));
    }

    private static double DphiDl(double l, double b)
    {
        double r = OracleRadius(l);
        return b / (r * Math.Sqrt(r * r - b * b));
    }

    /// <summary>
    /// Azimuth swept from infinity on one side to infinity on the other by a ray with b &lt; ρ: 2 × (exterior asin(b/R_m),
    /// flare by quadrature, cylinder a·b/(ρ√(ρ² − b²))).
    /// </summary>
    /// <summary>The flare's r from integrating s in closed form, ρ + w(5t⁴/2 − 3t⁵ + t⁶): fast, and checked against <see cref="OracleRadius"/>.</summary>
    internal static double ClosedRadius(double l)
    {
        double u = Math.Abs(l) - HalfLength;
        if (u <= 0) return Rho;
        if (u >= Width) return Rho + Width / 2 + u - Width;
        double t = u / Width;
        return Rho + Width * t * t * t * t * (2.5 - 3 * t + t * t);
    }

    /// <summary><see cref="CrossingSweepToInfinity"/> with <see cref="ClosedRadius"/> (for root finding, where it is evaluated many times).</summary>
    internal static double FastCrossingSweepToInfinity(double b) =>
        2 * (Math.Asin(b / (Rho + Width / 2)) + GeodesicTestKit.Integrate(l => b / (ClosedRadius(l) * Math.Sqrt(ClosedRadius(l) * ClosedRadius(l) - b * b)), HalfLength, HalfLength + Width, 1e-13)
            + HalfLength * b / (Rho * Math.Sqrt(Rho * Rho - b * b)));

    internal static double CrossingSweepToInfinity(double b) =>
        2 * (Math.Asin(b / (Rho + Width / 2)) + GeodesicTestKit.Integrate(l => DphiDl(l, b), HalfLength, HalfLength + Width, 1e-14)
            + HalfLength * b / (Rho * Math.Sqrt(Rho * Rho - b * b)));

    /// <summary>
    /// b &lt; ρ: the ray crosses the throat from r₀ on one side to r₀ on the other. Swept azimuth = 2 × (exterior, in closed
    /// form arccos(b/r₀) − arccos(b/R_m) since dℓ = dr there; flare by quadrature; cylinder a·b/(ρ√(ρ² − b²))).
    /// </summary>
    [Theory]
    [InlineData(0.3)]
    [InlineData(0.9)]
    public void ThroatCrossingRaySweepsTheQuadratureAzimuth(double b)
    {
        const double r0 = 20;
        double l0 = r0 + HalfLength + Width / 2 - Rho, rm = Rho + Width / 2;
        double exterior = Math.Acos(b / r0) - Math.Acos(b / rm);
        double flare = GeodesicTestKit.Integrate(l => DphiDl(l, b), HalfLength, HalfLength + Width, 1e-14);
        double cylinder = HalfLength * b / (Rho * Math.Sqrt(Rho * Rho - b * b));
        double exact = 2 * (exterior + flare + cylinder);
        double[] error = new double[2];
        double[] tolerances = [1e-10, 1e-14];
        for (int i = 0; i < 2; i++)
        {
            RayState4 end = GeodesicTestKit.Integrate(Wormhole, Ingoing(l0, b), tolerances[i], s => s.X[1] <= -l0, out int steps, eventValue: s => s.X[1] + l0);
            error[i] = Math.Abs(end.X[3] - exact);
            _out.WriteLine($"b = {b}, tol {tolerances[i]:E0}: swept {end.X[3]:R}, quadrature {exact:R}, diff {error[i]:E2}, {steps} steps");
            Wormhole.ToScene(in end.X, out int side);
            Assert.Equal(-1, side);
        }
        // DOPRI5 on a C³ profile; the quadrature matches a 30-digit mpmath evaluation to 1e-15. The error is the
        // integrator's and falls with the tolerance (measured b = 0.3: 9.0e-10 at 1e-10, 3.0e-13 at 1e-14; b = 0.9, which
        // winds 6.4 rad close to the throat: 1.8e-8, 6.2e-12), though not monotonically in between (b = 0.9: 2.3e-10 at
        // 1e-13), as r⁗ jumps at both ends of the flare and the embedded error estimate is only asymptotically right across
        // a jump. Bounds 5–16× the worst measured: 1e-7 and 1e-10, far below the ~1e-4 a wrong flare coefficient would give.
        Assert.True(error[0] < 1e-7, $"tol 1e-10: swept azimuth off the quadrature by {error[0]:E2}");
        Assert.True(error[1] < 1e-10, $"tol 1e-14: swept azimuth off the quadrature by {error[1]:E2}");
    }

    /// <summary>
    /// b &gt; R_m: the ray never enters the support, so it is a straight line; from r₀ back out to r₀ it sweeps exactly
    /// 2 arccos(b/r₀) (deflection 0). The Ellis wormhole of the same throat bends the same ray measurably.
    /// </summary>
    [Fact]
    public void RayThatMissesTheMouthIsNotDeflected()
    {
        const double r0 = 30, b = 2.0;
        Assert.True(b > Profile.MouthRadius);
        double l0 = Profile.ProperLength(r0);
        RayState4 end = GeodesicTestKit.Integrate(Wormhole, Ingoing(l0, b), 1e-12, s => s.K[1] > 0 && s.X[1] >= l0, out _, eventValue: s => s.X[1] - l0);
        double deflection = end.X[3] - 2 * Math.Acos(b / r0);
        var ellis = new MorrisThorneMetric<EllisProfile>(new EllisProfile(Rho));
        double le = Math.Sqrt(r0 * r0 - Rho * Rho);
        var x = new Vector4d(0, le, Math.PI / 2, 0);
        ellis.InverseMetric(in x, out Metric4 inv);
        RayState4 ellisEnd = GeodesicTestKit.Integrate(ellis, new RayState4(in x, inv.Apply(new Vector4d(-1, -Math.Sqrt(1 - b * b / (r0 * r0)), 0, b))),
            1e-12, s => s.K[1] > 0 && s.X[1] >= le, out _, eventValue: s => s.X[1] - le);
        double ellisDeflection = ellisEnd.X[3] - 2 * Math.Acos(b / r0);
        _out.WriteLine($"b = {b}: compact flare deflection {deflection:E2}, Ellis {ellisDeflection:E2}");
        // Flat space in a spherical chart: the integrator's error alone (tol 1e-12; measured 1.4e-12). Bound 1e-11; Ellis
        // bends the same ray by 0.23 rad.
        Assert.True(Math.Abs(deflection) < 1e-11, $"deflection {deflection:E2}");
        Assert.True(ellisDeflection > 0.1, $"Ellis deflection {ellisDeflection:E2}");
    }
}
