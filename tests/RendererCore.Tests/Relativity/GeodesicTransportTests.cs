using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>Geodesic transport: RaySeg chains, envelope bounds and termination codes.</summary>
public class GeodesicTransportTests
{
    private struct Recorder : ISegmentSink
    {
        public List<RaySeg> Segments;
        public int Limit;
        public bool Accept(in RaySeg segment)
        {
            Segments.Add(segment);
            return Segments.Count < Limit;
        }
    }

    private static Recorder NewRecorder(int limit = int.MaxValue) => new() { Segments = new List<RaySeg>(), Limit = limit };

    private static readonly KerrSchildMetric Hole = KerrSchildMetric.Schwarzschild(1);

    private static GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>> Transport(int maxSteps = 100_000, double escape = 1000) =>
        new(Hole, new GeodesicSettings(tolerance: 1e-9, maxSteps: maxSteps, escapeRadius: escape));

    [Fact]
    public void ChainIsContinuousAndItsEnvelopeContainsTheTruePath()
    {
        // b = 5.5 M: the ray swings ~1.3 turns around the photon sphere, the hardest bending short of capture.
        RayState4 start = SchwarzschildDeflectionTests.StartWithImpactParameter(Hole, 200, 5.5);
        Recorder rec = NewRecorder();
        GeodesicResult result = Transport(escape: 200).Advance(in start, ref rec);
        Assert.Equal(TerminationCode.Escaped, result.Transport.Termination);
        List<RaySeg> segs = rec.Segments;
        Assert.Equal(segs.Count, result.Transport.Segments);
        for (int i = 1; i < segs.Count; i++)
        {
            Assert.Equal(segs[i - 1].B, segs[i].A);
            Assert.True(segs[i].TraveledB >= segs[i - 1].TraveledB + segs[i].ChordLength * (1 - 1e-12));
        }
        Assert.Equal(segs[^1].B, result.Transport.Final.Position);

        // Oracle path: the same ray at tol 1e-12 with steps ≤ 0.2 (thousands of points). Every point must lie
        // inside some segment's capsule (distance to the chord ≤ RadiusBound, plus 1e-7 for the two
        // integrations' difference at tol 1e-9 vs 1e-12).
        double worstExcess = double.NegativeInfinity;
        GeodesicTestKit.Integrate(Hole, start, 1e-12, s => Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2]) > 200 && s.X[1] * s.K[1] + s.X[2] * s.K[2] > 0,
            out _, s =>
            {
                var p = new Double3(s.X[1], s.X[2], s.X[3]);
                double best = double.PositiveInfinity;
                foreach (RaySeg seg in segs) best = Math.Min(best, Distance(p, seg.A, seg.B) - seg.RadiusBound);
                worstExcess = Math.Max(worstExcess, best);
            }, maxStep: 0.2);
        Assert.True(worstExcess <= 1e-7, $"true path leaves the envelope by {worstExcess:E2}");
        // The envelope is not vacuous: bent segments carry real, but small, radii.
        double maxRadius = 0;
        foreach (RaySeg seg in segs) maxRadius = Math.Max(maxRadius, seg.RadiusBound);
        Assert.InRange(maxRadius, 1e-6, 1.0);
    }

    private static double Distance(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = Double3.Dot(ab, ab);
        double t = len2 > 0 ? Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (p - (a + ab * t)).Length();
    }

    [Theory]
    [InlineData(4.0, TerminationCode.Horizon)]
    [InlineData(5.1, TerminationCode.Horizon)]
    [InlineData(5.3, TerminationCode.Escaped)]
    [InlineData(20.0, TerminationCode.Escaped)]
    public void CaptureAndEscapeAreReported(double b, TerminationCode expected)
    {
        RayState4 start = SchwarzschildDeflectionTests.StartWithImpactParameter(Hole, 500, b);
        Recorder rec = NewRecorder();
        Assert.Equal(expected, Transport(escape: 500).Advance(in start, ref rec).Transport.Termination);
        if (expected == TerminationCode.Horizon)
            Assert.True(rec.Segments[^1].B.Length() <= 2 * (1 + 1e-2) + 1e-9);
    }

    [Fact]
    public void PastDirectedCameraRaysAreCapturedToo()
    {
        // A scene ray aimed at the hole, launched past-directed (the default): it cannot cross the ingoing
        // chart's horizon but must still stop at the margin, not stall.
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(1, 0.9),
            new GeodesicSettings(tolerance: 1e-9, escapeRadius: 100));
        Recorder rec = NewRecorder();
        TransportResult r = t.Advance(new RayState3(new Double3(-50, 0.5, 0.3), new Double3(1, 0, 0)), ref rec);
        Assert.Equal(TerminationCode.Horizon, r.Termination);
        Assert.True(r.Steps < 2000, $"{r.Steps} steps");
    }

    /// <summary>
    /// The step policy's inward prediction: on fly-bys from r = 500 down to the photon sphere, most inward steps must
    /// not pay a rejected trial. Without the prediction the controller, which only sees the previous step's error,
    /// overshoots on nearly every inward step (measured: 19–25 % of attempts rejected at b = 5.3, 8 and 12); with it,
    /// 3–6 %. The bound 10 % sits between the two, so it fails if the prediction is lost.
    /// </summary>
    [Theory]
    [InlineData(5.3)]
    [InlineData(8.0)]
    [InlineData(12.0)]
    public void InwardStepPredictionKeepsRejectionsRare(double b)
    {
        RayState4 start = SchwarzschildDeflectionTests.StartWithImpactParameter(Hole, 500, b);
        Recorder rec = NewRecorder();
        // Loose tolerance and a loose radius cap, so the error controller, not the cap, sets the steps.
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(Hole,
            new GeodesicSettings(tolerance: 1e-6, escapeRadius: 500, maxStepFractionOfRadius: 1.0));
        TransportResult r = t.Advance(in start, ref rec).Transport;
        double fraction = (double)r.RejectedSteps / (r.Steps + r.RejectedSteps);
        Assert.True(fraction < 0.10, $"b = {b}: {r.RejectedSteps} rejected of {r.Steps + r.RejectedSteps} attempts");
    }

    /// <summary>
    /// The disk crossing is found on the dense output by a bracketing root finder: the reported point lies on the
    /// plane z = 0 (to 10⁻⁹ M: the 10⁻¹³-of-a-step bracket times steps of at most a few M, plus the dense output's
    /// O(h⁵) error at tolerance 10⁻¹⁰) and at the orbital radius reported, and the segment chain ends exactly there.
    /// </summary>
    [Theory]
    [InlineData(0.0, 0.02)]
    [InlineData(0.9, -0.05)]
    [InlineData(0.9, 0.3)]
    public void DiskCrossingLandsOnThePlane(double spin, double tilt)
    {
        var m = new KerrSchildMetric(1, spin);
        var t = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(m,
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 200, maxStepFractionOfRadius: 1.0), default, new ThinDisk(3, 40));
        Recorder rec = NewRecorder();
        var origin = new Double3(-60, 8, 30);
        var dir = new Double3(60, -8 + 10 * tilt, -30 - 5);
        GeodesicResult r = t.AdvanceScene(new RayState3(origin, dir * (1 / dir.Length())), ref rec);
        Assert.True(r.HitDisk, $"ray ended {r.Transport.Termination}");
        Assert.True(Math.Abs(r.DiskPoint.Z) < 1e-9, $"crossing at z = {r.DiskPoint.Z:E2}");
        Assert.Equal(r.DiskPoint, rec.Segments[^1].B);
        Assert.True(Math.Abs(m.RadiusAt(r.DiskPoint.X, r.DiskPoint.Y, r.DiskPoint.Z) - r.DiskRadius) < 1e-9);
    }

    [Fact]
    public void MaxStepsAndSinkStopAreReported()
    {
        RayState4 start = SchwarzschildDeflectionTests.StartWithImpactParameter(Hole, 500, 20);
        Recorder rec = NewRecorder();
        Assert.Equal(TerminationCode.MaxSteps, Transport(maxSteps: 3).Advance(in start, ref rec).Transport.Termination);
        Assert.Equal(3, rec.Segments.Count);
        Recorder limited = NewRecorder(limit: 2);
        Assert.Equal(TerminationCode.Stopped, Transport().Advance(in start, ref limited).Transport.Termination);
        Assert.Equal(2, limited.Segments.Count);
    }

    [Fact]
    public void NonFiniteStartIsANumericalFailure()
    {
        var start = new RayState4(new Vector4d(0, double.NaN, 0, 0), new Vector4d(1, 1, 0, 0));
        Recorder rec = NewRecorder();
        Assert.Equal(TerminationCode.NumericalFailure, Transport().Advance(in start, ref rec).Transport.Termination);
    }

    [Fact]
    public void MinkowskiSceneRayIsTheStraightTierZeroPath()
    {
        var t = new GeodesicTransport<MinkowskiMetric, DormandPrince5<RayState4>>(default, new GeodesicSettings(escapeRadius: 50));
        var start = new RayState3(new Double3(1, 2, -3), new Double3(0.3, -0.4, 0.5));
        Recorder rec = NewRecorder();
        TransportResult r = t.Advance(start, ref rec);
        Assert.Equal(TerminationCode.Escaped, r.Termination);
        foreach (RaySeg seg in rec.Segments)
        {
            // Every sample lies on the line: the distance to the Tier-0 ray is rounding-sized, and so is the envelope's
            // geometric part; the rest is the tolerance allowance, tol·|(1 + max(|Aⁱ|, |Bⁱ|))ᵢ| ≤ tol·(√3 + |A| + |B|).
            Double3 offset = seg.B - start.Position;
            Double3 along = start.Direction * Double3.Dot(offset, start.Direction);
            Assert.True((offset - along).Length() < 1e-12 * (1 + offset.Length()));
            double allowance = t.Settings.Tolerance * (Math.Sqrt(3) + seg.A.Length() + seg.B.Length());
            Assert.True(seg.RadiusBound < allowance * (1 + 1e-3) + 1e-8 * (1 + seg.ChordLength));
            Assert.Equal(offset.Length(), seg.TraveledB, 1e-9);
        }
        Assert.Equal(start.Direction.X, r.Final.Direction.X, 1e-9);
    }

    [Fact]
    public void WormholeRayEndsOnTheFarSide()
    {
        var m = new MorrisThorneMetric<EllisProfile>(new EllisProfile(1));
        var t = new GeodesicTransport<MorrisThorneMetric<EllisProfile>, DormandPrince5<RayState4>>(m,
            new GeodesicSettings(tolerance: 1e-9, escapeRadius: 30));
        var x = new Vector4d(0, 20, Math.PI / 2, 0);
        m.InverseMetric(in x, out Metric4 inv);
        double b = 0.5, r = Math.Sqrt(401);
        var start = new RayState4(in x, inv.Apply(new Vector4d(-1, -Math.Sqrt(1 - b * b / (r * r)), 0, b)));
        Recorder rec = NewRecorder();
        GeodesicResult res = t.Advance(in start, ref rec);
        Assert.Equal(TerminationCode.Escaped, res.Transport.Termination);
        Assert.Equal(-1, res.Side);
        Assert.True(res.Final.X[1] < 0);
    }
}
