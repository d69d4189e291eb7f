using System;
using System.Globalization;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// Cross-tier check. In isotropic coordinates Schwarzschild is ds² = −A dt² + B(dρ² + ρ²dΩ²), so its light rays
/// are, in the isotropic chart, the rays of the GRIN medium n = √(B/A) = (1 + M/2ρ)³/(1 − M/2ρ), and the optical
/// angular momentum n·ρ·sin ψ is b = L/E. The Tier-0 GRIN transport (an Expression field) and the Tier-2 geodesic
/// (Kerr–Schild chart, whose spatial radius is the Schwarzschild r = ρ(1 + M/2ρ)²) must sweep the same azimuth
/// between two crossings of one sphere: the angular coordinates of both charts are the same.
/// </summary>
/// <remarks>
/// The field lives in a sphere of isotropic radius R. Dividing n by n(R) changes no ray (Fermat's principle is
/// invariant under a constant factor) and makes n continuous at the rim, so inside R the Tier-0 rays are exactly
/// the Schwarzschild rays; outside they are straight lines, which only matters for the asymptotic deflection.
/// </remarks>
public class IsotropicSchwarzschildCrossTierTests
{
    private const double M = 1;
    private readonly ITestOutputHelper _out;
    public IsotropicSchwarzschildCrossTierTests(ITestOutputHelper output) { _out = output; }

    private static double IndexAt(double rho) => Math.Pow(1 + M / (2 * rho), 3) / (1 - M / (2 * rho));

    /// <summary>Isotropic ρ of a Schwarzschild r ≥ 2M: the outer root of ρ² + (M − r)ρ + M²/4 = 0.</summary>
    private static double IsotropicRadius(double r) => 0.5 * (r - M + Math.Sqrt(r * r - 2 * M * r));

    private static double Radius(in RayState4 s) => Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2] + s.X[3] * s.X[3]);

    private static double Unwrap(double d) => d > Math.PI ? d - 2 * Math.PI : d < -Math.PI ? d + 2 * Math.PI : d;

    /// <summary>Tier 2: swept azimuth from the start (on the sphere r0, inbound) until the ray is back at r0 outbound.</summary>
    private static double GeodesicSweep(double b, out double r0)
    {
        var hole = KerrSchildMetric.Schwarzschild(M);
        RayState4 start = SchwarzschildDeflectionTests.StartWithImpactParameter(hole, 1000, b);
        double rs = Radius(in start);
        r0 = rs;
        double sweep = 0, last = Math.Atan2(start.X[2], start.X[1]);
        GeodesicTestKit.Integrate(hole, start, 1e-12,
            s => s.X[1] * s.K[1] + s.X[2] * s.K[2] > 0 && Radius(in s) >= rs,
            out _, s => { double a = Math.Atan2(s.X[2], s.X[1]); sweep += Unwrap(a - last); last = a; },
            s => Radius(in s) - rs);
        return Math.Abs(sweep);
    }

    /// <summary>
    /// Tier 0: a ray along +x at height y0 = b/n(R) (n·ρ·sin ψ = b inside, with the scaled index 1 outside) through
    /// the Expression field of support radius R. Entry and exit points on the sphere come from the straight lines
    /// outside it (the start line, and the final line traced back), so no step straddling the rim is interpolated.
    /// </summary>
    private static (double Sweep, double Deflection, int Steps) GrinSweep(double b, double R)
    {
        double nR = IndexAt(R);
        string formula = string.Create(CultureInfo.InvariantCulture,
            $"(1 + {M / 2:R}/r)^3 / (1 - {M / 2:R}/r) / {nR:R}");
        SceneSnapshot snapshot = TransportHarness.Snapshot(new FieldSourceDesc
        {
            Path = "isotropic-schwarzschild", Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Expression,
            Expression = formula, ROuter = R,
        });
        double y0 = b / nR;
        var settings = TransportHarness.Settings(IntegratorKind.DOPRI5, 1, tolerance: 1e-12, maxStep: 50, escapeRadius: 1.5 * R);
        var (result, _) = TransportHarness.Trace(snapshot, settings, new Double3(-R - 1, y0, 0), Double3.UnitX);
        Assert.Equal(TerminationCode.Escaped, result.Termination);

        var entry = new Double3(-Math.Sqrt(R * R - y0 * y0), y0, 0);
        Double3 x = result.Final.Position, d = result.Final.Direction;
        double along = Double3.Dot(x, d);
        Double3 exit = x - d * (along - Math.Sqrt(along * along - (x.LengthSquared() - R * R)));
        // Above the hole the ray turns clockwise: the azimuth decreases from entry to exit by π + (deflection so far).
        double sweep = Math.Atan2(entry.Y, entry.X) - Math.Atan2(exit.Y, exit.X);
        if (sweep < 0) sweep += 2 * Math.PI;
        double deflection = Math.Abs(Math.Atan2(d.Y, d.X));
        return (sweep, deflection, result.Steps);
    }

    [Theory]
    [InlineData(8.0)]
    [InlineData(20.0)]
    [InlineData(60.0)]
    public void GrinMediumAndGeodesicSweepTheSameAzimuth(double b)
    {
        double tier2 = GeodesicSweep(b, out double r0);
        double R = IsotropicRadius(r0);
        var (tier0, _, steps) = GrinSweep(b, R);
        double exact = SchwarzschildDeflectionTests.ExactSweep(b, r0);
        _out.WriteLine($"b = {b}: R = {R:F4} (r0 = {r0:F4}), Tier 0 {tier0:R} ({steps} steps), Tier 2 {tier2:R}, " +
                       $"quadrature {exact:R}; |0−2| {Math.Abs(tier0 - tier2):E2}, |0−q| {Math.Abs(tier0 - exact):E2}, " +
                       $"|2−q| {Math.Abs(tier2 - exact):E2}");
        // Both tiers at tolerance 1e-12 over a ~2000 M path. Measured |Tier 0 − Tier 2| ≤ 3.4e-11 rad (b = 8, 642
        // GRIN steps), 7e-12 at b = 20, 3e-13 at b = 60; the bound 1e-9 is ~30× the worst, still eight orders below
        // the deflections compared. The Tier-0 exit point is rebuilt from the final line, whose direction error is
        // of the same order, so the bound also covers that reconstruction.
        Assert.True(Math.Abs(tier0 - tier2) < 1e-9, $"Tier 0 {tier0:R} vs Tier 2 {tier2:R}");
        Assert.True(Math.Abs(tier0 - exact) < 1e-9, $"Tier 0 {tier0:R} vs quadrature {exact:R}");
    }

    [Theory]
    [InlineData(8.0)]
    [InlineData(60.0)]
    public void TruncatedMediumMissesOnlyTheDeflectionBeyondItsSupport(double b)
    {
        const double R = 1000;
        var (_, deflection, _) = GrinSweep(b, R);
        double infinite = SchwarzschildDeflectionTests.ExactSweep(b, 0) - Math.PI;
        // Beyond the support the medium is straight; the weak-field deflection a straight line at impact b
        // would still pick up for |x| > √(R² − b²) is 2·(2M/b)(1 − √(R² − b²)/R) ≈ 2Mb/R² (first order in M).
        double truncation = 2 * (2 * M / b) * (1 - Math.Sqrt(R * R - b * b) / R);
        double missing = infinite - deflection;
        _out.WriteLine($"b = {b}: GRIN deflection {deflection:R}, exact ∞ {infinite:R}, missing {missing:E4}, " +
                       $"weak-field estimate {truncation:E4}");
        // The estimate neglects higher orders in M/b and b/R; measured it is within 0.15 % of the missing deflection
        // (1.5976e-5 vs 1.6000e-5 at b = 8, 1.1993e-4 vs 1.2011e-4 at b = 60). Allowing 2 % of it plus the
        // integration error (1e-9) shows that the finite support, and not a numerical error, is what separates the
        // truncated medium from the exact deflection: the two differ by 16–120× that error.
        Assert.True(Math.Abs(missing - truncation) < 0.02 * truncation + 1e-9,
            $"missing deflection {missing:E4} vs estimate {truncation:E4}");
    }
}
