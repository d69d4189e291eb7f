using System;
using System.Collections.Generic;
using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>
/// The lane-parallel GRIN transport against the scalar one (oracle: <see cref="GrinTransport"/> itself, tolerance zero):
/// for rays through each analytic profile the lanes take (the default scene's Luneburg lens and fish-eye; Eaton, skewed
/// Linear and Polynomial fields with index jumps, a Gordon-model field, Power and Exponential curves, overlaps), every segment (A, B, TraveledB,
/// RadiusBound, end event), start state, step count and result field is equal bit for bit, on 8 (AVX-512), 4 (AVX2) and
/// 1 lane; rays stopped by their sink, at the step limit and with constraint projection included.
/// </summary>
public class GrinLanesTests
{
    private static readonly Affine3 Skewed = Affine3.FromTrs(new Double3(0.2, 1.0, -0.3), new Double3(20, -35, 60), new Double3(1.3, 0.8, 1.1));

    /// <summary>The default scene's two lenses.</summary>
    private static SceneSnapshot Lenses() => TransportHarness.Snapshot(
        new FieldSourceDesc { Path = "luneburg", Curve = FieldCurveType.Luneburg, ROuter = 0.95, WorldFromLocal = Affine3.FromTrs(new Double3(-1.25, 1.2, 1.6), default, Double3.One) },
        new FieldSourceDesc { Path = "fisheye", Curve = FieldCurveType.MaxwellFishEye, Amplitude = 2, ROuter = 0.95, ProfileRadius = 0.95,
            WorldFromLocal = Affine3.FromTrs(new Double3(1.25, 1.2, 1.6), default, Double3.One) });

    /// <summary>Eaton, a skewed Linear field whose edge is an index jump, a Polynomial one overlapping it, and a Gordon-model fish-eye cut inside its support.</summary>
    private static SceneSnapshot Mixed() => TransportHarness.Snapshot(
        new FieldSourceDesc { Path = "a-eaton", Curve = FieldCurveType.Eaton, ROuter = 0.8, WorldFromLocal = Affine3.FromTrs(new Double3(-1.3, 1.0, 1.5), default, Double3.One) },
        new FieldSourceDesc { Path = "b-linear", Curve = FieldCurveType.Linear, A = 1, B = -0.5, Amplitude = 0.3, RInner = 0.2, ROuter = 0.7, WorldFromLocal = Skewed },
        new FieldSourceDesc { Path = "c-poly", Curve = FieldCurveType.Polynomial, A = 0.3, B = 0.5, C = -0.6, Amplitude = 0.2, ROuter = 0.6,
            WorldFromLocal = Affine3.FromTrs(new Double3(0.55, 1.1, -0.2), default, Double3.One) },
        new FieldSourceDesc { Path = "d-gordon", Model = MetricModel.GordonMetric, Curve = FieldCurveType.MaxwellFishEye, Amplitude = 1.3, ROuter = 0.5, ProfileRadius = 0.9,
            WorldFromLocal = Affine3.FromTrs(new Double3(1.4, 1.0, 1.2), default, Double3.One) });

    /// <summary>Power and Exponential curves (evaluated lane by lane by the scalar law), overlapping, with jumps at their edges.</summary>
    private static SceneSnapshot Curves() => TransportHarness.Snapshot(
        new FieldSourceDesc { Path = "a-power", Curve = FieldCurveType.Power, A = 0.8, B = 2.5, C = 0.1, Amplitude = 0.3, ROuter = 0.8,
            WorldFromLocal = Affine3.FromTrs(new Double3(-0.4, 1.1, 1.0), default, Double3.One) },
        new FieldSourceDesc { Path = "b-exp", Curve = FieldCurveType.Exponential, A = 0.9, B = 2.2, C = -0.05, Amplitude = 0.25, RInner = 0.1, ROuter = 0.7, WorldFromLocal = Skewed });

    private static TransportSettings Settings(int maxSteps = 4000, bool project = false) =>
        new(IntegratorKind.DOPRI5, 1e-7, 0.04, 1e-4, 0.5, 0, 1, 4, maxSteps, 50, project);

    /// <summary>Rays from a camera-like point towards the fields, some from random points inside them.</summary>
    private static RayState3[] Rays(SceneSnapshot s, int count, int seed)
    {
        var rng = new Random(seed);
        var rays = new RayState3[count];
        Aabb3 region = s.FieldRegion;
        for (int i = 0; i < count; i++)
        {
            Double3 target = region.Min + new Double3(rng.NextDouble() * (region.Max.X - region.Min.X), rng.NextDouble() * (region.Max.Y - region.Min.Y),
                rng.NextDouble() * (region.Max.Z - region.Min.Z));
            Double3 origin = i % 5 == 4 ? target : new Double3(0.3 * (rng.NextDouble() - 0.5), 1.1, 5);
            Double3 direction = i % 5 == 4 ? RandomFields.InBall(rng, 1).Normalized() : target - origin;
            rays[i] = new RayState3(origin, direction);
        }
        return rays;
    }

    public static IEnumerable<object[]> Widths()
    {
        yield return [1];
        if (Vector256.IsHardwareAccelerated) yield return [4];
        if (Vector512.IsHardwareAccelerated) yield return [8];
    }

    [Theory]
    [MemberData(nameof(Widths))]
    public void LanesGiveTheScalarChainsBitForBit(int width)
    {
        foreach ((SceneSnapshot scene, TransportSettings settings, int seed) in new[]
                 {
                     (Lenses(), Settings(), 1), (Mixed(), Settings(), 2), (Mixed(), Settings(maxSteps: 40), 3), (Lenses(), Settings(project: true), 4),
                     (Curves(), Settings(), 5),
                 })
        {
            RayState3[] rays = Rays(scene, 40, seed);
            int stopAt(int ray) => ray % 7 == 3 ? 2 : int.MaxValue;
            var transport = new GrinRayTransport<FieldSystem, DormandPrince5<GrinState>>(scene.FieldSystem, settings, FieldVolumes.Of(scene));
            Assert.True(GrinLaneTransport.TryCreate(in transport, out GrinLaneTransport lanes, out string reason), reason);
            var feed = new RecordingFeed(rays, stopAt);
            switch (width)
            {
                case 8: lanes.Advance<Lanes512, RecordingFeed>(ref feed); break;
                case 4: lanes.Advance<Lanes256, RecordingFeed>(ref feed); break;
                default: lanes.Advance<ScalarLanes, RecordingFeed>(ref feed); break;
            }
            int jumps = 0, steps = 0;
            var terminations = new HashSet<TerminationCode>();
            for (int i = 0; i < rays.Length; i++)
            {
                var sink = new RecordingSink(stopAt(i));
                TransportResult expected = transport.Advance(rays[i], ref sink, ref sink);
                RayLog got = feed.Logs[i];
                Assert.True(got.Finished, $"ray {i} never finished");
                AssertSameResult(expected, got.Result, i);
                Assert.Equal(sink.Log.Segments.Count, got.Segments.Count);
                for (int k = 0; k < got.Segments.Count; k++)
                {
                    AssertSameSegment(sink.Log.Segments[k], got.Segments[k], i, k);
                    AssertSameStart(sink.Log.Starts[k], got.Starts[k], i, k);
                    Assert.Equal(sink.Log.Steps[k], got.Steps[k]);
                }
                jumps += expected.InterfaceEvents;
                steps += expected.Steps;
                terminations.Add(expected.Termination);
            }
            Assert.True(steps > 300, $"only {steps} steps: the rays barely enter the fields");
            if (settings.MaxSteps == 40) Assert.Contains(TerminationCode.MaxSteps, terminations);
            else Assert.Contains(TerminationCode.Escaped, terminations);
            Assert.Contains(TerminationCode.Stopped, terminations);
            if (seed == 2) Assert.True(jumps > 0, "no ray met the Linear field's index jump");
        }
    }

    [Fact]
    public void FieldsTheLanesDoNotTakeAreRefusedWithTheReason()
    {
        SceneSnapshot s = TransportHarness.Snapshot(new FieldSourceDesc { Path = "box", Shape = FieldShapeType.BoxVolume });
        var transport = new GrinRayTransport<FieldSystem, DormandPrince5<GrinState>>(s.FieldSystem, Settings(), FieldVolumes.Of(s));
        Assert.False(GrinLaneTransport.TryCreate(in transport, out _, out string reason));
        Assert.Contains("BoxVolume", reason);
        var rk4 = new GrinRayTransport<FieldSystem, RungeKutta4<GrinState>>(Lenses().FieldSystem, Settings(), FieldVolumes.Of(Lenses()));
        Assert.False(GrinLaneTransport.TryCreate(in rk4, out _, out reason));
        Assert.Contains("DOPRI5", reason);
    }

    private static void AssertSameResult(in TransportResult e, in TransportResult a, int ray)
    {
        Assert.True(e.Termination == a.Termination, $"ray {ray}: {e.Termination} vs {a.Termination}");
        Assert.Equal((e.Steps, e.Segments, e.RejectedSteps, e.CappedRadiusBounds, e.InterfaceEvents), (a.Steps, a.Segments, a.RejectedSteps, a.CappedRadiusBounds, a.InterfaceEvents));
        Same(e.MaxConstraintDrift, a.MaxConstraintDrift); Same(e.InterfaceLoss, a.InterfaceLoss);
        Same(e.Final.Position, a.Final.Position); Same(e.Final.Direction, a.Final.Direction); Same(e.Final.PathLength, a.Final.PathLength);
    }

    private static void AssertSameSegment(in RaySeg e, in RaySeg a, int ray, int k)
    {
        Assert.True(Bits(e.A) == Bits(a.A) && Bits(e.B) == Bits(a.B), $"ray {ray} segment {k}: {e.A}→{e.B} vs {a.A}→{a.B}");
        Same(e.TraveledB, a.TraveledB); Same(e.RadiusBound, a.RadiusBound);
        Assert.Equal(e.EndEvent, a.EndEvent);
    }

    private static void AssertSameStart(in RayState3 e, in RayState3 a, int ray, int k)
    {
        Assert.True(Bits(e.Position) == Bits(a.Position) && Bits(e.Direction) == Bits(a.Direction), $"ray {ray} start {k}");
        Same(e.PathLength, a.PathLength); Same(e.InterfaceLoss, a.InterfaceLoss);
    }

    private static void Same(double e, double a) => Assert.Equal(BitConverter.DoubleToInt64Bits(e), BitConverter.DoubleToInt64Bits(a));

    private static void Same(Double3 e, Double3 a) => Assert.Equal(Bits(e), Bits(a));

    private static (long, long, long) Bits(Double3 v) =>
        (BitConverter.DoubleToInt64Bits(v.X), BitConverter.DoubleToInt64Bits(v.Y), BitConverter.DoubleToInt64Bits(v.Z));

    private sealed class RayLog
    {
        public readonly List<RaySeg> Segments = [];
        public readonly List<RayState3> Starts = [];
        public readonly List<int> Steps = [];
        public RayState3 Pending;
        public int PendingSteps;
        public TransportResult Result;
        public bool Finished;
    }

    /// <summary>The scalar transport's sink: every segment with the start state and step count reported before it.</summary>
    private struct RecordingSink(int stopAfter) : ISegmentSink, ISegmentStartSink<RayState3>
    {
        public readonly RayLog Log = new();

        public readonly void SegmentStart(in RayState3 start, int steps) { Log.Pending = start; Log.PendingSteps = steps; }

        public readonly bool Accept(in RaySeg segment)
        {
            Log.Segments.Add(segment); Log.Starts.Add(Log.Pending); Log.Steps.Add(Log.PendingSteps);
            return Log.Segments.Count < stopAfter;
        }
    }

    /// <summary>The lanes' feed: the same records per ray, whichever lane traces it.</summary>
    private struct RecordingFeed(RayState3[] rays, Func<int, int> stopAt) : IGrinRayFeed
    {
        public readonly RayLog[] Logs = Array.ConvertAll(rays, _ => new RayLog());
        private readonly int[] _rayOfLane = new int[8];
        private int _next;

        public bool TryNext(int lane, out RayState3 ray)
        {
            ray = default;
            if (_next >= rays.Length) return false;
            _rayOfLane[lane] = _next;
            ray = rays[_next++];
            return true;
        }

        public readonly void SegmentStart(int lane, in RayState3 start, int steps)
        {
            RayLog log = Logs[_rayOfLane[lane]];
            log.Pending = start; log.PendingSteps = steps;
        }

        public readonly bool Accept(int lane, in RaySeg segment)
        {
            int ray = _rayOfLane[lane];
            RayLog log = Logs[ray];
            log.Segments.Add(segment); log.Starts.Add(log.Pending); log.Steps.Add(log.PendingSteps);
            return log.Segments.Count < stopAt(ray);
        }

        public readonly void Finished(int lane, in TransportResult result)
        {
            RayLog log = Logs[_rayOfLane[lane]];
            Assert.False(log.Finished);
            log.Result = result; log.Finished = true;
        }
    }
}
