using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The pieces of the geodesic envelope bound, each against brute force: the Bernstein form and its convex-hull
/// distance, the dense outputs' degree in θ, the sup bounds of the spherical embedding (profiles, sin/cos, |X″|) and
/// the resulting radius on synthetic chart paths.
/// </summary>
public class GeodesicEnvelopeTests
{
    private const int Dense = 1001;
    private readonly ITestOutputHelper _out;
    public GeodesicEnvelopeTests(ITestOutputHelper output) { _out = output; }

    /// <summary>A random quartic in the power basis: c[0] + c[1]u + … + c[4]u⁴.</summary>
    private static Double3[] RandomPower(Random rng, double scale)
    {
        var c = new Double3[5];
        for (int i = 0; i < 5; i++) c[i] = RandomVector(rng) * (scale / (1 + i));
        return c;
    }

    private static Double3 Power(Double3[] c, double u) => c[0] + u * (c[1] + u * (c[2] + u * (c[3] + u * c[4])));
    private static Double3 PowerDerivative(Double3[] c, double u) => c[1] + u * (2 * c[2] + u * (3 * c[3] + u * 4 * c[4]));
    private static Double3 PowerSecondDerivative(Double3[] c, double u) => 2 * c[2] + u * (6 * c[3] + u * 12 * c[4]);

    private static Double3 RandomVector(Random rng) => new(2 * rng.NextDouble() - 1, 2 * rng.NextDouble() - 1, 2 * rng.NextDouble() - 1);

    [Fact]
    public void QuarterSamplesHermiteDataAndSubdivisionGiveTheSameQuartic()
    {
        var rng = new Random(1);
        double worst = 0;
        for (int n = 0; n < 500; n++)
        {
            Double3[] c = RandomPower(rng, Math.Pow(10, 4 * rng.NextDouble() - 2));
            Double3 offset = RandomVector(rng) * 100;
            c[0] += offset;
            double scale = c.Skip(1).Sum(v => v.Length());
            var sampled = BernsteinQuartic.FromQuarterSamples(Power(c, 0), Power(c, 0.25), Power(c, 0.5), Power(c, 0.75), Power(c, 1));
            var hermite = BernsteinQuartic.FromHermite(Power(c, 0), PowerDerivative(c, 0), PowerSecondDerivative(c, 0), Power(c, 1), PowerDerivative(c, 1));
            double t = rng.NextDouble();
            BernsteinQuartic left = sampled.Left(t);
            for (int k = 0; k < 20; k++)
            {
                double u = rng.NextDouble();
                worst = Math.Max(worst, (sampled.Evaluate(u) - Power(c, u)).Length() / scale);
                worst = Math.Max(worst, (hermite.Evaluate(u) - Power(c, u)).Length() / scale);
                worst = Math.Max(worst, (left.Evaluate(u) - Power(c, t * u)).Length() / scale);
            }
        }
        _out.WriteLine($"worst |Bernstein − power basis| / curve extent: {worst:E2}");
        // Rounding of a few dozen operations on values up to |offset|/scale ≈ 10⁴ times the extent: 1e-11 leaves room.
        Assert.True(worst < 1e-11, $"reconstruction error {worst:E2}");
    }

    [Fact]
    public void HullDistanceBoundsTheDistanceOfEveryCurvePointFromTheChord()
    {
        var rng = new Random(2);
        var tightness = new List<double>();
        for (int n = 0; n < 1000; n++)
        {
            Double3[] c = RandomPower(rng, 1);
            var q = BernsteinQuartic.FromQuarterSamples(Power(c, 0), Power(c, 0.25), Power(c, 0.5), Power(c, 0.75), Power(c, 1));
            // Chords between the curve's ends (the transport's case) and, every fourth curve, a chord with moved ends.
            Double3 a = q.P0, b = q.P4;
            if (n % 4 == 0) { a += RandomVector(rng) * 0.1; b += RandomVector(rng) * 0.1; }
            double brute = 0;
            for (int i = 0; i < Dense; i++) brute = Math.Max(brute, DistanceToSegment(q.Evaluate(i / (Dense - 1.0)), a, b));
            double bound = q.HullDistanceToSegment(a, b);
            Assert.True(brute <= bound * (1 + 1e-12) + 1e-15, $"curve {n}: brute-force distance {brute} above the hull bound {bound}");
            tightness.Add(brute / bound);
        }
        tightness.Sort();
        _out.WriteLine($"brute-force max / hull bound over {tightness.Count} random quartics: min {tightness[0]:F3}, " +
            $"median {tightness[tightness.Count / 2]:F3}, max {tightness[^1]:F4}");
    }

    [Theory]
    [InlineData(IntegratorKind.RK4)]
    [InlineData(IntegratorKind.RKF45)]
    [InlineData(IntegratorKind.DOPRI5)]
    public void DenseOutputsHaveDegreeAtMostFourInTheta(IntegratorKind kind)
    {
        // The envelope reads each step's path off five samples; that is exact only if Interpolate is a polynomial of
        // degree ≤ 4 in θ. Checked on strongly bent Kerr steps (r = 3…8 M, h = 0.5…1.5), where a fifth-degree term
        // would be a sizeable fraction of the step's own bending (≳ 1e-4 of its extent). Rounding of the 5×5 map on
        // values up to ~10× the extent (positions; k, which barely changes over a far step) stays below 1e-12: the
        // threshold 1e-10 separates the two.
        var m = new KerrSchildMetric(1, 0.9);
        var rng = new Random(3);
        double worst = 0;
        for (int n = 0; n < 50; n++)
        {
            Double3 from = UnitVector(rng) * (3 + 5 * rng.NextDouble());
            var s = new RayState4(new Vector4d(0, from.X, from.Y, from.Z), new Vector4d(-1, 0, 0, 0) + Spatial(UnitVector(rng)));
            new NullProjector().Project(in m, ref s);
            double h = 0.5 + rng.NextDouble();
            worst = Math.Max(worst, kind switch
            {
                IntegratorKind.RK4 => DegreeDefect<RungeKutta4<RayState4>>(m, s, h, rng),
                IntegratorKind.RKF45 => DegreeDefect<RungeKuttaFehlberg45<RayState4>>(m, s, h, rng),
                _ => DegreeDefect<DormandPrince5<RayState4>>(m, s, h, rng),
            });
        }
        _out.WriteLine($"{kind}: worst |Interpolate − quartic through five samples| / step extent {worst:E2}");
        Assert.True(worst < 1e-10, $"{kind}: the dense output is not a quartic in θ (defect {worst:E2})");
    }

    private static double DegreeDefect<TIntegrator>(KerrSchildMetric m, RayState4 s, double h, Random rng)
        where TIntegrator : struct, IIntegrator<RayState4>
    {
        var integrator = new TIntegrator();
        var system = new GeodesicSystem<KerrSchildMetric>(m);
        integrator.Step(ref system, in s, h, 1e-8, 1e-8, out _);
        double worst = 0;
        foreach (bool momentum in new[] { false, true })
        {
            Double3 At(ref TIntegrator i, double u) { RayState4 y = i.Interpolate(u); return SegmentSamples.Spatial(momentum ? y.K : y.X); }
            var q = BernsteinQuartic.FromQuarterSamples(At(ref integrator, 0), At(ref integrator, 0.25), At(ref integrator, 0.5),
                At(ref integrator, 0.75), At(ref integrator, 1));
            double extent = (q.P1 - q.P0).Length() + (q.P2 - q.P1).Length() + (q.P3 - q.P2).Length() + (q.P4 - q.P3).Length();
            for (int k = 0; k < 40; k++)
            {
                double u = rng.NextDouble();
                worst = Math.Max(worst, (q.Evaluate(u) - At(ref integrator, u)).Length() / extent);
            }
        }
        return worst;
    }

    [Fact]
    public void SinCosBoundsAreTheSupremaOverTheInterval()
    {
        var rng = new Random(4);
        for (int n = 0; n < 2000; n++)
        {
            double lo = 8 * rng.NextDouble() - 4, hi = lo + (n % 3 == 0 ? 4 : 0.5) * rng.NextDouble();
            GeodesicEnvelope.SinCosBounds(lo, hi, out double sin, out double cos);
            double s = 0, c = 0;
            for (int i = 0; i < Dense; i++)
            {
                double x = lo + (hi - lo) * i / (Dense - 1.0);
                s = Math.Max(s, Math.Abs(Math.Sin(x)));
                c = Math.Max(c, Math.Abs(Math.Cos(x)));
            }
            // Upper bounds, and not loose: sampling every (hi − lo)/1000 finds the peak to within half a spacing squared.
            double slack = 0.5 * Math.Pow((hi - lo) / (Dense - 1.0), 2) + 1e-15;
            Assert.True(s <= sin + 1e-15 && sin <= s + slack, $"[{lo}, {hi}]: sup|sin| {s} vs bound {sin}");
            Assert.True(c <= cos + 1e-15 && cos <= c + slack, $"[{lo}, {hi}]: sup|cos| {c} vs bound {cos}");
        }
    }

    [Fact]
    public void ProfileRadiusBoundsAreSupremaOfRAndItsDerivatives()
    {
        var rng = new Random(5);
        var ellis = new EllisProfile(1.3);
        var interstellar = new InterstellarProfile(1, 0.5, 0.3);
        for (int n = 0; n < 1000; n++)
        {
            double lo = 6 * rng.NextDouble() - 3, hi = lo + 2 * rng.NextDouble();
            Check(ellis, lo, hi);
            Check(interstellar, lo, hi);
        }

        static void Check<TProfile>(TProfile p, double lo, double hi) where TProfile : struct, IWormholeProfile
        {
            p.RadiusBounds(lo, hi, out double radius, out double slope, out double bend);
            double r = 0, s = 0, b = 0, d = 1e-5;
            for (int i = 0; i < 501; i++)
            {
                double l = lo + (hi - lo) * i / 500.0;
                r = Math.Max(r, p.Radius(l, out double drdl));
                s = Math.Max(s, Math.Abs(drdl));
                // r″ by a central difference of r′ (exact r′ from the profile); across the Interstellar kink this is a
                // value between the one-sided limits, so still ≤ sup|r″|.
                p.Radius(l + d, out double up);
                p.Radius(l - d, out double down);
                b = Math.Max(b, Math.Abs(up - down) / (2 * d));
            }
            Assert.True(r <= radius * (1 + 1e-14) && s <= slope + 1e-14, $"{typeof(TProfile).Name} [{lo}, {hi}]: r, |r′| {r}, {s} vs {radius}, {slope}");
            // Central-difference error ~ d²·|r‴| ≈ 1e-10·(1/a² or 1/M²): 1e-8 covers it.
            Assert.True(b <= bend + 1e-8, $"{typeof(TProfile).Name} [{lo}, {hi}]: |r″| {b} vs bound {bend}");
        }
    }

    public enum Chart { BoyerLindquist, Ellis, Interstellar }

    [Theory]
    [InlineData(Chart.BoyerLindquist)]
    [InlineData(Chart.Ellis)]
    [InlineData(Chart.Interstellar)]
    public void SphericalBendBoundAndRadiusContainTheEmbeddedCurve(Chart chart)
    {
        switch (chart)
        {
            case Chart.BoyerLindquist: SphericalCase(new BoyerLindquistKerrMetric(1, 0.9), 2, 40, chart); break;
            case Chart.Ellis: SphericalCase(new MorrisThorneMetric<EllisProfile>(new EllisProfile(1)), -5, 5, chart); break;
            default: SphericalCase(new MorrisThorneMetric<InterstellarProfile>(new InterstellarProfile(1, 0.5, 0.3)), -3, 3, chart); break;
        }
    }

    /// <summary>
    /// Random chart quartics (ρ, ϑ, φ)(u): from near-straight to strongly bent, some passing near the axis and, on
    /// wormholes, through the throat and (Interstellar) the r″ kink. Oracles: |X″| by central differences of
    /// X(u) = ToScene(path(u)) over 1001 points, and the brute-force largest distance of X(u) from the chord.
    /// </summary>
    private void SphericalCase<TMetric>(TMetric metric, double rhoLo, double rhoHi, Chart chart) where TMetric : struct, IMetricField
    {
        var rng = new Random(6 + (int)chart);
        var bendTightness = new List<double>();
        var radiusTightness = new List<double>();
        for (int n = 0; n < 300; n++)
        {
            double rho = rhoLo + (rhoHi - rhoLo) * rng.NextDouble(), theta = n % 5 == 0 ? 0.05 + 0.1 * rng.NextDouble() : 0.3 + 2.5 * rng.NextDouble();
            double size = Math.Pow(10, -3 + 3 * rng.NextDouble());
            var c = new Double3[5];
            c[0] = new Double3(rho, theta, 6 * rng.NextDouble());
            for (int i = 1; i < 5; i++) c[i] = RandomVector(rng) * (size / i) * (i == 1 ? 1 : 0.5);
            // Radial extents up to ~|ρ|·size, angles up to ~size rad (near the axis it may cross it: still a valid curve).
            c[1] = new Double3(c[1].X * Math.Max(1, Math.Abs(rho)), c[1].Y, c[1].Z);
            var path = BernsteinQuartic.FromQuarterSamples(Power(c, 0), Power(c, 0.25), Power(c, 0.5), Power(c, 0.75), Power(c, 1));
            if (chart == Chart.BoyerLindquist && path.Min().X < 1.5) continue; // stay outside the horizon's r ≤ 1.44

            var box = GeodesicEnvelope.SphericalBox.Of(in metric, path.Min(), path.Max());
            double bend = GeodesicEnvelope.SceneBendBound(in box, in path);
            Double3 a = Scene(metric, path.P0), b = Scene(metric, path.P4);
            double du = 1e-3, worstBend = 0, worstDistance = 0;
            for (int i = 0; i < Dense; i++)
            {
                double u = i / (Dense - 1.0);
                Double3 x = Scene(metric, path.Evaluate(u));
                worstDistance = Math.Max(worstDistance, DistanceToSegment(x, a, b));
                if (u >= du && u <= 1 - du)
                    worstBend = Math.Max(worstBend, (Scene(metric, path.Evaluate(u + du)) - x * 2 + Scene(metric, path.Evaluate(u - du))).Length() / (du * du));
            }
            // Central differences: truncation du²·|X⁗|/12 and rounding 4ε|X|/du²; 1e-5 relative plus 1e-8 absolute covers both here.
            Assert.True(worstBend <= bend * (1 + 1e-5) + 1e-8, $"{chart} curve {n}: |X″| reaches {worstBend}, bound {bend}");
            if (bend > 0) bendTightness.Add(worstBend / bend);

            RayState4 s0 = State(Power(c, 0)), s1 = State(Power(c, 0.25)), s2 = State(Power(c, 0.5)), s3 = State(Power(c, 0.75)), s4 = State(Power(c, 1));
            var samples = new SegmentSamples(in s1, in s2, in s3, in s4, a, Scene(metric, s1), Scene(metric, s2), Scene(metric, s3), b, 1);
            var start = new StartOnly(s0);
            double radius = GeodesicEnvelope.Radius(in metric, ref start, in samples, 1e-8, samples.PolylineLength());
            Assert.True(worstDistance <= radius, $"{chart} curve {n}: distance {worstDistance} from the chord, radius {radius}");
            radiusTightness.Add(worstDistance / radius);
        }
        bendTightness.Sort();
        radiusTightness.Sort();
        Assert.True(radiusTightness.Count > 200, "too few curves");
        _out.WriteLine($"{chart}: sup|X″| / bound median {bendTightness[bendTightness.Count / 2]:F3}, max {bendTightness[^1]:F4}; " +
            $"distance / radius median {radiusTightness[radiusTightness.Count / 2]:F3}, max {radiusTightness[^1]:F4}");
    }

    private static RayState4 State(Double3 chart) => new(new Vector4d(0, chart.X, chart.Y, chart.Z), default);
    private static Double3 Scene<TMetric>(TMetric m, Double3 chart) where TMetric : struct, IMetricField =>
        m.ToScene(new Vector4d(0, chart.X, chart.Y, chart.Z), out _);
    private static Double3 Scene<TMetric>(TMetric m, RayState4 s) where TMetric : struct, IMetricField => m.ToScene(in s.X, out _);
    private static Vector4d Spatial(Double3 v) => new(0, v.X, v.Y, v.Z);

    private static Double3 UnitVector(Random rng)
    {
        double z = 2 * rng.NextDouble() - 1, phi = 2 * Math.PI * rng.NextDouble(), rho = Math.Sqrt(1 - z * z);
        return new Double3(rho * Math.Cos(phi), rho * Math.Sin(phi), z);
    }

    private static double DistanceToSegment(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = Double3.Dot(ab, ab);
        double t = len2 > 0 ? Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (p - (a + ab * t)).Length();
    }

    /// <summary>
    /// Stands for an integrator whose dense output is the synthetic path itself: a method of its own order (no Hermite
    /// model) without an error estimate (no tolerance allowance), so the radius is the geometric bound alone. The
    /// envelope asks it for the step's start only (a whole step needs no other interpolation).
    /// </summary>
    private readonly struct StartOnly(RayState4 start) : IIntegrator<RayState4>
    {
        public IntegratorKind Kind => IntegratorKind.DOPRI5;
        public int Order => 5;
        public bool HasErrorEstimate => false;
        public bool HasDenseOutput => true;
        public RayState4 Step<TSystem>(ref TSystem system, in RayState4 y, double h, double absTol, double relTol, out double errorNorm)
            where TSystem : struct, IOdeSystem<RayState4> => throw new NotSupportedException();
        public RayState4 Interpolate(double theta) => theta == 0 ? start : throw new NotSupportedException("only the start is known");
        public void Reset() { }
    }
}
