using System;
using System.Collections.Generic;
using System.Runtime.Intrinsics;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// Several rays per register against one at a time, bit for bit (the oracle is the scalar code itself: the lane code
/// must reproduce its IEEE operation sequence exactly, so the tolerance is zero): the Kerr–Schild acceleration, one
/// DOPRI5 step with its error norm and dense output, and whole transports of random camera rays (segments, their start
/// states, step counts, results) on 8, 4 and 1 lanes.
/// </summary>
public class GeodesicLanesTests
{
    private static readonly KerrSchildMetric Kerr = new(1, 0.9);

    /// <summary>Random chart states around a Kerr hole: r from 1.5 M to 120 M, all directions, k^t of either sign.</summary>
    private static RayState4 RandomState(Random rng)
    {
        double r = 1.5 + 118 * rng.NextDouble(), ct = 2 * rng.NextDouble() - 1, ph = 2 * Math.PI * rng.NextDouble(), st = Math.Sqrt(1 - ct * ct);
        var x = new Vector4d(rng.NextDouble() * 50, r * st * Math.Cos(ph), r * st * Math.Sin(ph), r * ct);
        var k = new Vector4d(rng.NextDouble() * 2 - 1, rng.NextDouble() * 2 - 1, rng.NextDouble() * 2 - 1, rng.NextDouble() * 2 - 1);
        return new RayState4(in x, in k, rng.NextDouble() * 10);
    }

    private static void AssertSame(double expected, double actual, string what) =>
        Assert.True(BitConverter.DoubleToInt64Bits(expected) == BitConverter.DoubleToInt64Bits(actual), $"{what}: {expected:R} vs {actual:R}");

    private static void AccelerationMatches<T>() where T : struct, IDoubleLanes<T>
    {
        var rng = new Random(19);
        var field = new KerrSchildLaneField(in Kerr);
        for (int trial = 0; trial < 200; trial++)
        {
            var lanes = new RayLanes<T>();
            var states = new RayState4[T.Count];
            for (int i = 0; i < T.Count; i++) { states[i] = RandomState(rng); lanes.Set(i, in states[i]); }
            RayLanes<T> d = GeodesicLaneStepper<T>.Derivative(in field, in lanes);
            for (int i = 0; i < T.Count; i++)
            {
                Vector4d expected = Kerr.GeodesicAcceleration(in states[i].X, in states[i].K);
                RayState4 got = d.Get(i, 0);
                for (int c = 0; c < 4; c++) AssertSame(expected[c], got.K[c], $"a^{c} lane {i}");
            }
        }
    }

    [Fact]
    public void KerrSchildAccelerationOverLanesIsTheScalarOneBitForBit()
    {
        AccelerationMatches<ScalarLanes>();
        AccelerationMatches<Lanes256>();
        AccelerationMatches<Lanes512>();
    }

    private static void StepMatches<T>() where T : struct, IDoubleLanes<T>
    {
        var rng = new Random(7);
        var field = new KerrSchildLaneField(in Kerr);
        var system = new GeodesicSystem<KerrSchildMetric>(Kerr);
        for (int trial = 0; trial < 50; trial++)
        {
            var y = new RayLanes<T>();
            T h = default;
            var states = new RayState4[T.Count];
            double[] steps = new double[T.Count];
            for (int i = 0; i < T.Count; i++)
            {
                states[i] = RandomState(rng);
                y.Set(i, in states[i]);
                // Steps from 10⁻³ to 10 M: accepted and rejected ones at tolerance 10⁻⁸.
                steps[i] = Math.Pow(10, -3 + 4 * rng.NextDouble());
                h[i] = steps[i];
            }
            RayLanes<T> k1 = GeodesicLaneStepper<T>.Derivative(in field, in y);
            GeodesicLaneStepper<T> stepper = default;
            RayLanes<T> y1 = stepper.Step(in field, in y, in k1, h, 1e-8, 1e-8, out T error);
            for (int i = 0; i < T.Count; i++)
            {
                DormandPrince5<RayState4> scalar = default;
                RayState4 expected = scalar.Step(ref system, in states[i], steps[i], 1e-8, 1e-8, out double expectedError);
                AssertSame(expectedError, error[i], $"error norm lane {i}");
                Assert.True(expected.SameBits(y1.Get(i, 0)), $"state lane {i}");
                DormandPrince5<RayState4> adopted = default;
                stepper.AdoptLane(i, 0, ref adopted);
                foreach (double theta in new[] { 0.25, 0.5, 0.731 })
                    Assert.True(scalar.Interpolate(theta).SameBits(adopted.Interpolate(theta)), $"dense output lane {i} at {theta}");
            }
        }
    }

    [Fact]
    public void DormandPrinceStepOverLanesIsTheScalarStepBitForBit()
    {
        StepMatches<ScalarLanes>();
        StepMatches<Lanes256>();
        StepMatches<Lanes512>();
    }

    /// <summary>Everything a transport reports for one ray, as bits, in call order.</summary>
    private sealed class Trace
    {
        public readonly List<long> Bits = [];
        public void Add(double v) => Bits.Add(BitConverter.DoubleToInt64Bits(v));
        public void Add(Double3 v) { Add(v.X); Add(v.Y); Add(v.Z); }
        public void Add(in RayState4 s) { for (int c = 0; c < 4; c++) { Add(s.X[c]); Add(s.K[c]); } Add(s.Lambda); Add(s.ConstraintDrift); }
        public void Start(in GeodesicSegmentStart s, int steps) { Bits.Add(-1); Add(in s.State); Add(s.PathLength); Add(s.LambdaSpan); Bits.Add(steps); }
        public void Segment(in RaySeg s) { Bits.Add(-2); Add(s.A); Add(s.B); Add(s.TraveledB); Add(s.RadiusBound); Bits.Add(s.Universe); }
        public void Result(in GeodesicResult g)
        {
            TransportResult t = g.Transport;
            Bits.Add(-3); Bits.Add((long)t.Termination); Bits.Add(t.Steps); Bits.Add(t.Segments); Bits.Add(t.RejectedSteps); Bits.Add(t.Universe);
            Add(t.Final.Position); Add(t.Final.Direction); Add(t.Final.PathLength); Add(t.MaxConstraintDrift); Add(t.FrequencyRatio);
            Bits.Add(t.HitDisk ? 1 : 0); Add(t.DiskRadius); Add(t.DiskTime); Add(t.DiskAngularVelocity);
            Add(in g.Final); Add(g.DiskFrequencyRatio); Add(g.InfinityFrequencyRatio);
        }
    }

    private struct TraceSink(Trace trace) : ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        public bool Accept(in RaySeg segment) { trace.Segment(in segment); return true; }
        public void SegmentStart(in GeodesicSegmentStart start, int steps) => trace.Start(in start, steps);
    }

    /// <summary>Hands out the rays in order and records each ray's calls in its own trace, whichever lane runs it.</summary>
    private struct TraceFeed(RayState3[] rays, Trace[] traces) : IGeodesicRayFeed
    {
        private readonly int[] _rayOfLane = new int[8];
        private int _next;
        public int Done;

        public bool TryNext(int lane, out RayState3 ray)
        {
            ray = default;
            if (_next >= rays.Length) return false;
            _rayOfLane[lane] = _next;
            ray = rays[_next++];
            return true;
        }

        public readonly void SegmentStart(int lane, in GeodesicSegmentStart start, int steps) => traces[_rayOfLane[lane]].Start(in start, steps);
        public readonly bool Accept(int lane, in RaySeg segment) { traces[_rayOfLane[lane]].Segment(in segment); return true; }
        public void Finished(int lane, in GeodesicResult result) { traces[_rayOfLane[lane]].Result(in result); Done++; }
    }

    /// <summary>
    /// The benchmark camera (r = 100 M, 80°, a = 0.9, disk 6–20 M): rays towards the hole and its disk, so rays hit the disk,
    /// fall in, escape, or run out of steps, with a few from other origins (their own tetrad).
    /// </summary>
    private static RayState3[] CameraRays(Random rng, int count, Double3 origin)
    {
        var rays = new RayState3[count];
        Double3 toHole = (-origin).Normalized();
        for (int i = 0; i < count; i++)
        {
            var jitter = new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5) * 0.5;
            Double3 from = i % 17 == 5 ? origin + new Double3(0, 3, -2) : origin;
            rays[i] = new RayState3(from, (toHole + jitter).Normalized());
        }
        return rays;
    }

    private static void TransportMatches<T>(GeodesicSettings settings) where T : struct, IDoubleLanes<T>
    {
        var origin = new Double3(98.4808, 0, 17.3648);
        Double3 forward = (-origin).Normalized(), right = Double3.Cross(forward, Double3.UnitZ).Normalized(), up = Double3.Cross(right, forward);
        var transport = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(Kerr, settings,
            new TetradLaunch(ObserverKind.Zamo, 0, origin, right, up, forward), new ThinDisk(6, 20));
        RayState3[] rays = CameraRays(new Random(3), 24, origin);
        var expected = new Trace[rays.Length];
        var kinds = new HashSet<TerminationCode>();
        for (int i = 0; i < rays.Length; i++)
        {
            expected[i] = new Trace();
            var sink = new TraceSink(expected[i]);
            GeodesicResult r = transport.AdvanceScene(rays[i], ref sink, ref sink);
            expected[i].Result(in r);
            kinds.Add(r.Transport.Termination);
        }
        var traces = new Trace[rays.Length];
        for (int i = 0; i < rays.Length; i++) traces[i] = new Trace();
        var feed = new TraceFeed(rays, traces);
        transport.AdvanceLanes<T, TraceFeed>(ref feed);
        Assert.Equal(rays.Length, feed.Done);
        for (int i = 0; i < rays.Length; i++)
        {
            List<long> a = expected[i].Bits, b = traces[i].Bits;
            int first = 0;
            while (first < Math.Min(a.Count, b.Count) && a[first] == b[first]) first++;
            Assert.True(a.Count == b.Count && first == a.Count, $"{typeof(T).Name}: ray {i} differs from word {first} of {a.Count} ({b.Count} words)");
        }
        Assert.True(kinds.Count >= 2, "the rays should end in more than one way: " + string.Join(", ", kinds));
    }

    [Fact]
    public void LaneTransportGivesEveryRayTheScalarTransportsBits()
    {
        // The renderer's defaults (tolerance 10⁻⁸, steps ≤ 0.1 r), escape at 200 M as the benchmark.
        var defaults = new GeodesicSettings(escapeRadius: 200);
        TransportMatches<Lanes512>(defaults);
        TransportMatches<Lanes256>(defaults);
        TransportMatches<ScalarLanes>(defaults);
        // Null projection every 3 steps (a lane's first stage recomputed mid-ray), few steps (MaxSteps ends), loose tolerance.
        TransportMatches<Lanes512>(new GeodesicSettings(tolerance: 1e-5, escapeRadius: 200, projectEverySteps: 3, maxSteps: 60, maxStepFractionOfRadius: 1.0));
    }
}
