using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// RaySeg's promise for Tier-2 segments: the exact geodesic from each segment's start state, over the segment's affine
/// interval, stays within RadiusBound of the chord. Oracle: DOPRI5 at tolerance 1e-13 from the recorded start state
/// (its error, ~1e-13 of the coordinates, is far below the 1e-9 absolute slack), sampled at 64 evenly spaced λ.
/// Random rays in Kerr (a ≤ 0.998, near and far, captured and escaping, with and without a disk), Kerr in
/// Boyer–Lindquist coordinates, Ellis and Interstellar wormholes (throat crossings included), for RK4, RKF45 and
/// DOPRI5, on production-like and on coarse (bench) settings.
/// </summary>
public class GeodesicEnvelopePropertyTests
{
    private const int ReferenceSamples = 64;
    private const double ReferenceTolerance = 1e-13;
    private readonly ITestOutputHelper _out;
    public GeodesicEnvelopePropertyTests(ITestOutputHelper output) { _out = output; }

    public enum Spacetime { Kerr, KerrDisk, KerrBL, Ellis, Interstellar }

    private sealed class Stats
    {
        public int Rays, Segments, Unresolved, NeededEndGap;
        public double WorstExact, WorstDenseOutput, WorstGap, WorstKinkGap;
        public string Worst = "", WorstGapLabel = "";
        public readonly List<double> OverOld = new(), GeometricOverOld = new(), Fatness = new(), OldFatness = new();
    }

    private readonly record struct Emitted(RaySeg Segment, RayState4 Start, double Step);

    private struct Recorder<TInner> : ISegmentSink where TInner : struct, IIntegrator<RayState4>
    {
        public List<Emitted> Items;
        public bool Accept(in RaySeg segment)
        {
            Items.Add(new Emitted(segment, GeodesicStepTap<TInner>.LastStart, GeodesicStepTap<TInner>.LastStep));
            return true;
        }
    }

    [Theory]
    [InlineData(Spacetime.Kerr, IntegratorKind.DOPRI5)]
    [InlineData(Spacetime.Kerr, IntegratorKind.RKF45)]
    [InlineData(Spacetime.Kerr, IntegratorKind.RK4)]
    [InlineData(Spacetime.KerrDisk, IntegratorKind.DOPRI5)]
    [InlineData(Spacetime.KerrDisk, IntegratorKind.RKF45)]
    [InlineData(Spacetime.KerrDisk, IntegratorKind.RK4)]
    [InlineData(Spacetime.KerrBL, IntegratorKind.DOPRI5)]
    [InlineData(Spacetime.KerrBL, IntegratorKind.RKF45)]
    [InlineData(Spacetime.KerrBL, IntegratorKind.RK4)]
    [InlineData(Spacetime.Ellis, IntegratorKind.DOPRI5)]
    [InlineData(Spacetime.Ellis, IntegratorKind.RKF45)]
    [InlineData(Spacetime.Ellis, IntegratorKind.RK4)]
    [InlineData(Spacetime.Interstellar, IntegratorKind.DOPRI5)]
    [InlineData(Spacetime.Interstellar, IntegratorKind.RKF45)]
    [InlineData(Spacetime.Interstellar, IntegratorKind.RK4)]
    public void ExactPathStaysInsideEverySegmentsCapsule(Spacetime spacetime, IntegratorKind kind)
    {
        var rng = new Random(4242 + 31 * (int)spacetime + (int)kind);
        var stats = new Stats();
        // RK4's fixed steps give several times as many segments per ray.
        for (int ray = 0, rays = kind == IntegratorKind.RK4 ? 8 : 16; ray < rays; ray++)
        {
            // Half the rays on production-like settings (tol 1e-8, steps ≤ 0.1 r), half on the bench's coarse ones
            // (tol 1e-5, steps ≤ r): long, strongly bent steps are the hard case for a bound.
            bool coarse = ray % 2 == 1;
            var settings = new GeodesicSettings(tolerance: coarse ? 1e-5 : 1e-8, initialStep: kind == IntegratorKind.RK4 ? 0.25 : 1e-2,
                maxStepFractionOfRadius: coarse ? 1.0 : 0.1, maxSteps: 20_000, escapeRadius: 100);
            string label = $"ray {ray}{(coarse ? " coarse" : "")}";
            switch (spacetime)
            {
                case Spacetime.Kerr:
                case Spacetime.KerrDisk:
                {
                    var m = new KerrSchildMetric(1, 0.998 * rng.NextDouble());
                    ThinDisk disk = spacetime == Spacetime.KerrDisk ? new ThinDisk(3, 20) : default;
                    Run(m, kind, settings, disk, RandomStart(m, rng, 12), double.NaN, stats, label);
                    break;
                }
                case Spacetime.KerrBL:
                {
                    var m = new BoyerLindquistKerrMetric(1, 0.998 * rng.NextDouble());
                    Run(m, kind, settings, ray % 4 < 2 ? new ThinDisk(3, 20) : default, RandomStart(m, rng, 12), double.NaN, stats, label);
                    break;
                }
                case Spacetime.Ellis:
                {
                    var m = new MorrisThorneMetric<EllisProfile>(new EllisProfile(1));
                    Run(m, kind, settings, default, RandomStart(m, rng, 3), double.NaN, stats, label);
                    break;
                }
                default:
                {
                    var m = new MorrisThorneMetric<InterstellarProfile>(new InterstellarProfile(1, 0.5, 0.3));
                    Run(m, kind, settings, default, RandomStart(m, rng, 3), m.Profile.HalfLength, stats, label);
                    break;
                }
            }
        }
        foreach (List<double> list in new[] { stats.OverOld, stats.GeometricOverOld, stats.Fatness, stats.OldFatness }) list.Sort();
        _out.WriteLine($"{spacetime} {kind}: {stats.Rays} rays, {stats.Segments} segments; worst exact-path distance/RadiusBound " +
            $"{stats.WorstExact:F4} ({stats.Worst}); worst dense-output distance/RadiusBound {stats.WorstDenseOutput:F4}; " +
            $"{stats.NeededEndGap} needed the end gap, {stats.Unresolved} without a reference");
        if (kind != IntegratorKind.RK4)
            _out.WriteLine($"  worst |exact − model|/tolerance allowance {stats.WorstGap:F4} ({stats.WorstGapLabel}); " +
                $"on steps across the r″ kink {stats.WorstKinkGap:F4}");
        _out.WriteLine($"  new bound / old sampled estimate: {Summary(stats.OverOld)}");
        _out.WriteLine($"  the same without the tolerance allowance: {Summary(stats.GeometricOverOld)}");
        _out.WriteLine($"  RadiusBound / chord: {Summary(stats.Fatness)}; old estimate / chord: {Summary(stats.OldFatness)}");
        Assert.True(stats.Segments > 250, $"too few segments ({stats.Segments}) to say anything");
        Assert.True(stats.WorstDenseOutput <= 1, $"dense output leaves a capsule: ratio {stats.WorstDenseOutput}");
        Assert.True(stats.WorstExact <= 1, $"exact path leaves a capsule: ratio {stats.WorstExact} ({stats.Worst})");
        // DOPRI5's dense output is of the method's own order, and the tolerance allowance is meant to cover its distance from
        // the exact path (the controller's estimate, asymptotically an overestimate for the propagated fifth-order solution).
        // RKF45's Hermite model carries its own O(h⁵) interpolation error, which no estimate measures: reported, not assumed.
        if (kind == IntegratorKind.DOPRI5)
            Assert.True(stats.WorstGap <= 1, $"exact path farther from the dense output than the allowance: {stats.WorstGap} ({stats.WorstGapLabel})");
    }

    private static string Summary(List<double> sorted) =>
        $"min {sorted[0]:G3}, median {Quantile(sorted, 0.5):G3}, 90 % {Quantile(sorted, 0.9):G3}, 99 % {Quantile(sorted, 0.99):G3}, max {sorted[^1]:G3}";

    private static double Quantile(List<double> sorted, double q) => sorted[(int)Math.Min(sorted.Count - 1, Math.Floor(q * sorted.Count))];

    /// <param name="kink">|ℓ| where the wormhole's r″ jumps (Interstellar), NaN for smooth metrics.</param>
    private static void Run<TMetric>(TMetric metric, IntegratorKind kind, GeodesicSettings settings, ThinDisk disk, RayState4 start,
        double kink, Stats stats, string label) where TMetric : struct, IMetricField
    {
        switch (kind)
        {
            case IntegratorKind.RK4: Run<TMetric, RungeKutta4<RayState4>>(metric, settings, disk, start, kink, stats, label); break;
            case IntegratorKind.RKF45: Run<TMetric, RungeKuttaFehlberg45<RayState4>>(metric, settings, disk, start, kink, stats, label); break;
            default: Run<TMetric, DormandPrince5<RayState4>>(metric, settings, disk, start, kink, stats, label); break;
        }
    }

    private static void Run<TMetric, TInner>(TMetric metric, GeodesicSettings settings, ThinDisk disk, RayState4 start, double kink,
        Stats stats, string label) where TMetric : struct, IMetricField where TInner : struct, IIntegrator<RayState4>
    {
        var transport = new GeodesicTransport<TMetric, GeodesicStepTap<TInner>>(metric, settings, default, disk);
        var sink = new Recorder<TInner> { Items = new List<Emitted>() };
        GeodesicResult result = transport.Advance(in start, ref sink);
        stats.Rays++;
        for (int i = 0; i < sink.Items.Count; i++)
        {
            Emitted e = sink.Items[i];
            // The last segment of a disk hit ends at the crossing, inside its step; its end state is the result's.
            double theta = i == sink.Items.Count - 1 && result.HitDisk ? (result.Final.Lambda - e.Start.Lambda) / e.Step : 1;
            Check<TMetric, TInner>(metric, e, theta, settings.Tolerance, kink, stats, $"{label} segment {i}/{sink.Items.Count} ({result.Transport.Termination})");
        }
    }

    private static void Check<TMetric, TInner>(TMetric metric, Emitted e, double theta, double tolerance, double kink, Stats stats,
        string label)
        where TMetric : struct, IMetricField where TInner : struct, IIntegrator<RayState4>
    {
        RaySeg seg = e.Segment;
        // Re-take the step to read the dense output the transport saw (same start state and size: same bits).
        var integrator = new TInner();
        var system = new GeodesicSystem<TMetric>(metric);
        RayState4 start = e.Start;
        integrator.Step(ref system, in start, e.Step, 1, 1, out _);
        // A partial step's θ is recovered from λ, to rounding; a whole step must end on B bit for bit.
        Double3 b = metric.ToScene(integrator.Interpolate(theta).X, out _);
        double mismatch = (b - seg.B).Length();
        Assert.True(theta < 1 ? mismatch <= 1e-10 * (1 + seg.B.Length() + seg.ChordLength / theta) : mismatch == 0,
            $"{label}: re-taken step ends at {b}, segment at {seg.B}");
        // The five samples as the transport takes them.
        RayState4 q1 = integrator.Interpolate(0.25 * theta), q2 = integrator.Interpolate(0.5 * theta),
            q3 = integrator.Interpolate(0.75 * theta), q4 = integrator.Interpolate(theta);
        var samples = new SegmentSamples(in q1, in q2, in q3, in q4, seg.A, metric.ToScene(in q1.X, out _),
            metric.ToScene(in q2.X, out _), metric.ToScene(in q3.X, out _), seg.B, theta);
        double length = samples.PolylineLength();
        // The harness sees what the transport computed: on a whole step the radius comes out bit for bit.
        if (theta >= 1)
            Assert.True(GeodesicEnvelope.Radius(in metric, ref integrator, in samples, tolerance, length) == seg.RadiusBound,
                $"{label}: the re-taken step gives another radius");
        double withoutAllowance = GeodesicEnvelope.Radius(in metric, ref integrator, in samples, 0, length);
        double allowance = (seg.RadiusBound - withoutAllowance) / (1 + EnvelopeBound.RelativeSlack);
        stats.Segments++;

        // The curve the tolerance allowance is measured from: the dense output itself where it is of the method's own order
        // (DOPRI5), else the step's quartic Hermite model, built here from f(y0) evaluated afresh.
        bool lowOrder = !default(TInner).HasDenseOutput;
        RayState4 stepEnd = integrator.Interpolate(1);
        Vector4d a0 = system.Derivative(in start).K;
        var dense = new Double3[ReferenceSamples];
        var model = new Double3[ReferenceSamples];
        double worstDense = 0;
        for (int j = 0; j < ReferenceSamples; j++)
        {
            double t = theta * (j + 1) / ReferenceSamples;
            dense[j] = metric.ToScene(integrator.Interpolate(t).X, out _);
            model[j] = lowOrder ? metric.ToScene(Hermite(in start, in a0, in stepEnd, e.Step, t), out _) : dense[j];
            worstDense = Math.Max(worstDense, DistanceToSegment(dense[j], seg.A, seg.B));
        }
        stats.WorstDenseOutput = Math.Max(stats.WorstDenseOutput, worstDense / seg.RadiusBound);

        List<RayState4>? exact = Reference(metric, e.Start, e.Start.Lambda + theta * e.Step, ReferenceSamples);
        bool estimated = default(TInner).HasErrorEstimate;
        if (exact is null)
        {
            // Only a step without error control may leave the exact path behind like this (a past-directed ray that
            // piles up against the Kerr–Schild horizon while RK4's fixed step jumps past it).
            Assert.False(estimated, $"{label}: the reference integration ran away");
            stats.Unresolved++;
        }
        else
        {
            double worstExact = 0, worstGap = 0;
            for (int j = 0; j < ReferenceSamples; j++)
            {
                Double3 p = metric.ToScene(exact[j].X, out _);
                worstExact = Math.Max(worstExact, DistanceToSegment(p, seg.A, seg.B));
                worstGap = Math.Max(worstGap, (p - model[j]).Length());
            }
            // RK4 has no error estimate, so its bound has no allowance for its local error: the chord ends on RK4's B, the
            // exact path on its own end point, and moving a chord end by δ moves every chord point by ≤ δ.
            double endGap = estimated ? 0 : (metric.ToScene(exact[^1].X, out _) - seg.B).Length();
            if (worstExact > seg.RadiusBound) stats.NeededEndGap++;
            double ratio = (worstExact - endGap) / seg.RadiusBound;
            if (ratio > stats.WorstExact)
            {
                stats.WorstExact = ratio;
                stats.Worst = $"{label}: |A| = {seg.A.Length():F3}, chord {seg.ChordLength:E3}, bound {seg.RadiusBound:E3}, " +
                    $"exact {worstExact:E3}, dense output {worstDense:E3}";
            }
            if (estimated)
            {
                // The allowance assumes the controller's estimate bounds the model's error. Across the Interstellar r″ kink
                // the estimate is known to mislead (docs/RELATIVITY.md), so those steps are kept apart.
                double lo = exact.Min(x => Math.Abs(x.X[1])), hi = exact.Max(x => Math.Abs(x.X[1]));
                bool acrossKink = Math.Min(lo, Math.Abs(start.X[1])) < kink && Math.Max(hi, Math.Abs(start.X[1])) > kink;
                double gapRatio = worstGap / allowance;
                if (acrossKink) stats.WorstKinkGap = Math.Max(stats.WorstKinkGap, gapRatio);
                else if (gapRatio > stats.WorstGap)
                {
                    stats.WorstGap = gapRatio;
                    stats.WorstGapLabel = $"{label}: |A| = {seg.A.Length():F3}, h = {e.Step:E3}, gap {worstGap:E3}, allowance {allowance:E3}";
                }
            }
        }

        double old = OldSampledEstimate(in samples);
        if (old > 0)
        {
            stats.OverOld.Add(seg.RadiusBound / old);
            stats.GeometricOverOld.Add(withoutAllowance / old);
        }
        if (seg.ChordLength > 0)
        {
            stats.Fatness.Add(seg.RadiusBound / seg.ChordLength);
            stats.OldFatness.Add(old / seg.ChordLength);
        }
    }

    /// <summary>
    /// x(θ) of the quartic with x0, h·k0, h²·a0 at θ = 0 and x1, h·k1 at θ = 1, in the power basis:
    /// x0 + θhk0 + θ²h²a0/2 + c3θ³ + c4θ⁴ with c3 + c4 = D and 3c3 + 4c4 = E.
    /// </summary>
    private static Vector4d Hermite(in RayState4 s0, in Vector4d a0, in RayState4 s1, double h, double t)
    {
        var x = new Vector4d();
        for (int i = 1; i <= 3; i++)
        {
            double d = s1.X[i] - s0.X[i] - h * s0.K[i] - 0.5 * h * h * a0[i], e = h * s1.K[i] - h * s0.K[i] - h * h * a0[i];
            double c4 = e - 3 * d, c3 = 4 * d - e;
            x[i] = s0.X[i] + t * (h * s0.K[i] + t * (0.5 * h * h * a0[i] + t * (c3 + t * c4)));
        }
        return x;
    }

    /// <summary>
    /// The exact geodesic from <paramref name="start"/> at <paramref name="count"/> λ evenly spaced up to
    /// <paramref name="lambdaEnd"/>: DOPRI5 at tol 1e-13, each sample reached by a step that ends on it
    /// (null if that takes over 20,000 steps).
    /// </summary>
    private static List<RayState4>? Reference<TMetric>(TMetric metric, RayState4 start, double lambdaEnd, int count)
        where TMetric : struct, IMetricField
    {
        var system = new GeodesicSystem<TMetric>(metric);
        var integrator = new DormandPrince5<RayState4>();
        var controller = new AdaptiveStepController(1e-14, 1e4, ReferenceTolerance, ReferenceTolerance);
        double span = lambdaEnd - start.Lambda, h = span / count;
        RayState4 y = start;
        var samples = new List<RayState4>(count);
        int steps = 0;
        for (int j = 1; j <= count; j++)
        {
            double target = start.Lambda + span * j / count;
            while (y.Lambda < target)
            {
                if (++steps > 20_000 || !y.IsFinite()) return null;
                double left = target - y.Lambda;
                bool last = h >= left * (1 - 1e-12);
                y = controller.Advance(ref integrator, ref system, in y, last ? left : h, out AdaptiveStepReport report);
                if (!last || report.StepTaken < left) h = report.NextStep;
                else { y.Lambda = target; break; }
            }
            samples.Add(y);
        }
        return samples;
    }

    /// <summary>The estimate this bound replaced: max(2d, K·L²/8) from the five samples (see the git history of GeodesicTransport).</summary>
    private static double OldSampledEstimate(in SegmentSamples s)
    {
        Double3 a = s.A, p1 = s.P1, p2 = s.P2, p3 = s.P3, b = s.B;
        double s1 = (p1 - a).Length(), s2 = (p2 - p1).Length(), s3 = (p3 - p2).Length(), s4 = (b - p3).Length();
        double length = s1 + s2 + s3 + s4;
        double deviation = Math.Max(DistanceToSegment(p1, a, b), Math.Max(DistanceToSegment(p2, a, b), DistanceToSegment(p3, a, b)));
        double k = Math.Max(Curvature(a, p1, p2, s1, s2), Math.Max(Curvature(p1, p2, p3, s2, s3), Curvature(p2, p3, b, s3, s4)));
        return length == 0 ? 0 : Math.Max(2 * deviation, k * length * length / 8) * (1 + EnvelopeBound.RelativeSlack)
            + EnvelopeBound.AbsoluteSlack * (1 + length);
    }

    private static double Curvature(Double3 p0, Double3 p1, Double3 p2, double s01, double s12)
    {
        double ds = 0.5 * (s01 + s12);
        return ds > 0 ? (p2 - p1 * 2 + p0).Length() / (ds * ds) : 0;
    }

    private static double DistanceToSegment(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = Double3.Dot(ab, ab);
        double t = len2 > 0 ? Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (p - (a + ab * t)).Length();
    }

    /// <summary>
    /// A past-directed null ray from a random point at scene radius 8…60 (the side near the hole half the time),
    /// aimed past the centre with an impact parameter up to <paramref name="maxImpact"/> (captures, orbits, escapes).
    /// </summary>
    private static RayState4 RandomStart<TMetric>(TMetric metric, Random rng, double maxImpact) where TMetric : struct, IMetricField
    {
        Double3 from = UnitVector(rng) * (rng.Next(2) == 0 ? 8 + 7 * rng.NextDouble() : 30 + 30 * rng.NextDouble());
        Double3 across = Double3.Cross(from, UnitVector(rng)).Normalized();
        Double3 direction = (across * (maxImpact * rng.NextDouble()) - from).Normalized();
        Vector4d x = ChartMap.PointFromScene(in metric, from);
        Vector4d v = ChartMap.VectorFromScene(in metric, in x, direction);
        var s = new RayState4(in x, new Vector4d(-1, v[1], v[2], v[3]));
        new NullProjector().Project(in metric, ref s);
        s.ConstraintDrift = 0;
        return s;
    }

    private static Double3 UnitVector(Random rng)
    {
        double z = 2 * rng.NextDouble() - 1, phi = 2 * Math.PI * rng.NextDouble(), rho = Math.Sqrt(1 - z * z);
        return new Double3(rho * Math.Cos(phi), rho * Math.Sin(phi), z);
    }
}
