using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>
/// RaySeg's contract: the true path between A and B lies in the capsule of radius RadiusBound around the chord.
/// Hypothesis of the bound (EnvelopeBound): n is continuous, so the path is C¹ with curvature ≤ |∇n|/n almost
/// everywhere. Fields here are therefore continuous at their support edges (f(1) = 0, Luneburg); an index jump
/// (f(1) ≠ 0) is a refracting interface and outside the bound's hypothesis. Kinks of ∇n (box radius |q|∞,
/// rInner, the Luneburg rim) are allowed: they keep the curvature bounded.
/// </summary>
public class RadiusBoundPropertyTests
{
    private const int SubSteps = 100;
    private readonly ITestOutputHelper _out;
    public RadiusBoundPropertyTests(ITestOutputHelper output) { _out = output; }

    private sealed class Stats
    {
        public int Segments, Vacuum, CurvedChecked, NeededEndSlack;
        public double WorstRatio, WorstExcess = double.NegativeInfinity;
    }

    [Theory]
    [InlineData(IntegratorKind.RK4, false)]
    [InlineData(IntegratorKind.DOPRI5, false)]
    [InlineData(IntegratorKind.Verlet, false)]
    // Sparse scenes: small fields spread far apart, so the curvature grid's cells (1/24 of the union box) are
    // coarse compared with the fields — the hard case for a sampled bound.
    [InlineData(IntegratorKind.RK4, true)]
    [InlineData(IntegratorKind.DOPRI5, true)]
    public void TruePathStaysInsideEverySegmentsCapsule(IntegratorKind kind, bool sparse)
    {
        var rng = new Random(20240611 + (int)kind + (sparse ? 1000 : 0));
        var stats = new Stats();
        // Production-like settings (curvature-adapted steps, a segment every 4 steps), not the test-tuned ones.
        var settings = TransportSettings.From(new RenderSettingsDesc()).With(kind, 1e-6, 0.05);
        for (int scene = 0; scene < 16; scene++)
        {
            FieldSourceDesc[] fields = sparse
                ? RandomFields.Scene(rng, 2 + rng.Next(3), spread: 5, minSize: 0.15, maxSize: 0.5)
                : RandomFields.Scene(rng, 1 + rng.Next(3));
            SceneSnapshot snapshot = TransportHarness.Snapshot(fields);
            for (int ray = 0; ray < 6; ray++)
            {
                Double3 origin = RandomFields.UnitVector(rng) * 8;
                // Aim at a field (sparse scenes are mostly empty space) or near the middle.
                Double3 target = sparse
                    ? fields[rng.Next(fields.Length)].WorldFromLocal.T + RandomFields.InBall(rng, 0.3)
                    : RandomFields.InBall(rng, 1.5);
                CheckRay(snapshot, settings, kind, new RayState3(origin, target - origin), stats, $"scene {scene} ray {ray}");
            }
        }
        _out.WriteLine($"{kind}{(sparse ? " sparse" : "")}: {stats.Segments} segments ({stats.Vacuum} vacuum, {stats.CurvedChecked} integrated checked); " +
            $"worst deviation/RadiusBound {stats.WorstRatio:F4}; worst excess over the bound {stats.WorstExcess:E2}; " +
            $"{stats.NeededEndSlack} needed the end-point slack");
        Assert.True(stats.CurvedChecked > 200, "too few integrated segments to say anything");
    }

    private static void CheckRay(SceneSnapshot snapshot, in TransportSettings settings, IntegratorKind kind, RayState3 start,
        Stats stats, string label)
    {
        FieldSystem field = snapshot.FieldSystem;
        var volumes = FieldVolumes.Of(snapshot);
        var steps = new List<StepRecord>();
        var sink = new SegmentRecorder();
        switch (kind)
        {
            case IntegratorKind.RK4: { var i = new RecordingIntegrator<RungeKutta4<GrinState>>(steps); GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); break; }
            case IntegratorKind.DOPRI5: { var i = new RecordingIntegrator<DormandPrince5<GrinState>>(steps); GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); break; }
            default: { var i = new RecordingIntegrator<StormerVerlet<GrinState>>(steps); GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); break; }
        }
        // A step was rejected iff the next step retries from the same start state.
        var accepted = new List<StepRecord>();
        for (int i = 0; i < steps.Count; i++)
            if (!(i + 1 < steps.Count && Same(steps[i + 1].Start, steps[i].Start))) accepted.Add(steps[i]);

        int next = 0;
        var system = new GrinRaySystem<FieldSystem>(field);
        foreach (RaySeg seg in sink.Segments)
        {
            stats.Segments++;
            if (next >= accepted.Count || accepted[next].Start.X != seg.A)
            {
                // Vacuum flight: the transport never integrated it (straightness is FlatSpaceTests' business).
                stats.Vacuum++;
                Assert.Equal(0, seg.RadiusBound);
                continue;
            }
            // Re-integrate the true path from the segment's full start state with 100× smaller RK4 steps over the
            // same σ span (RK4 at h/100 has local error ~1e-14 here: a reference, not a second opinion).
            GrinState fine = accepted[next].Start;
            double worst = 0;
            while (true)
            {
                StepRecord r = accepted[next++];
                var rk = new RungeKutta4<GrinState>();
                double h = r.H / SubSteps;
                for (int k = 0; k < SubSteps; k++)
                {
                    fine = rk.Step(ref system, in fine, h, 0, 0, out _);
                    worst = Math.Max(worst, TransportHarness.DistanceToSegment(fine.X, seg.A, seg.B));
                }
                if (r.End.X == seg.B) break;
                Assert.True(next < accepted.Count, $"{label}: segment end not found among the steps");
            }
            stats.CurvedChecked++;
            // Justified slack: the reference path ends at B_true, the transport's chord at B; their gap is the
            // transport's own integration error over the segment, and moving a chord end by δ moves every chord
            // point by ≤ δ. Beyond that only rounding (1e-12) is allowed.
            double endGap = (fine.X - seg.B).Length();
            double excess = worst - seg.RadiusBound;
            if (excess > 0) stats.NeededEndSlack++;
            stats.WorstExcess = Math.Max(stats.WorstExcess, excess);
            if (seg.RadiusBound > 0) stats.WorstRatio = Math.Max(stats.WorstRatio, worst / seg.RadiusBound);
            Assert.True(worst <= seg.RadiusBound + endGap + 1e-12,
                $"{label}: path leaves the capsule: deviation {worst:E3} > bound {seg.RadiusBound:E3} (+ end gap {endGap:E2}), " +
                $"segment {seg.A} → {seg.B}, arc {seg.TraveledB:F4}");
        }
    }

    private static bool Same(in GrinState a, in GrinState b) => a.X == b.X && a.P == b.P && a.S == b.S;
}
