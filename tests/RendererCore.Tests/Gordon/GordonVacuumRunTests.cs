using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>
/// Between media the Gordon metric is exactly η, so the transport crosses that space in one straight segment
/// (<see cref="IMetricField.FlatRunLength"/>). Oracle: the same rays integrated step by step through the same
/// metric without the media boxes (DOPRI5 on a flat metric is exact up to rounding, so it is the straight line too).
/// </summary>
public class GordonVacuumRunTests(ITestOutputHelper output)
{
    // A rotating power-law sphere (the bundled gordon-flow lens) and a uniformly moving second one.
    private static readonly FieldSourceDesc[] Media =
    [
        new() { Path = "fields/spin", Curve = FieldCurveType.Power, A = 1, B = 2, Amplitude = 0.5, ROuter = 0.8,
                WorldFromLocal = Affine3.Translation(new Double3(0, 0.9, 1)),
                Velocity = new MediumVelocityDesc { Kind = MediumVelocityKind.RigidRotation, AngularVelocity = new Double3(0, 0.6, 0) } },
        new() { Path = "fields/drift", Curve = FieldCurveType.Power, A = 1, B = 2, Amplitude = 0.3, ROuter = 0.5,
                WorldFromLocal = Affine3.Translation(new Double3(0.4, 0.5, -2)),
                Velocity = new MediumVelocityDesc { Kind = MediumVelocityKind.Uniform, Velocity = new Double3(0.3, 0, 0) } },
    ];

    [Theory]
    [InlineData(0.0, 0.9)]   // through the spinning sphere's centre
    [InlineData(0.45, 0.8)]  // through its moving rim
    [InlineData(0.4, 0.5)]   // misses the first, through the second
    [InlineData(2.0, 2.0)]   // misses both: one straight segment to the escape sphere
    public void VacuumRunsMatchStepByStepIntegration(double x0, double y0)
    {
        SceneSnapshot snap = SnapshotBuilder.Build(new SceneDescription { Fields = Media });
        MediumVelocityField velocity = GordonMedium.From(Media, snap.FieldSystem).Velocity;
        var settings = new GeodesicSettings(tolerance: 1e-11, initialStep: 0.01, minStep: 1e-10, maxStep: 0.2,
            maxStepFractionOfRadius: 0, maxSteps: 200_000, escapeRadius: 40, timeDirection: -1);
        var fast = new GeodesicTransport<GordonMetric<FieldSystem, MediumVelocityField, FieldVolumes>, DormandPrince5<RayState4>>(
            new(snap.FieldSystem, velocity, FieldVolumes.Of(snap)), settings);
        var slow = new GeodesicTransport<GordonMetric<FieldSystem, MediumVelocityField, FieldVolumes>, DormandPrince5<RayState4>>(new(snap.FieldSystem, velocity), settings);
        var start = new RayState3(new Double3(x0, y0, 6), new Double3(0, 0, -1));

        var fastChain = new SegmentRecorder();
        TransportResult f = fast.Advance(start, ref fastChain);
        var slowChain = new SegmentRecorder();
        TransportResult s = slow.Advance(start, ref slowChain);

        Assert.Equal(TerminationCode.Escaped, f.Termination);
        Assert.Equal(TerminationCode.Escaped, s.Termination);
        // Both end on the escape sphere; the media are crossed with different step sequences (the fast run enters
        // each box exactly on its face), each good to the 1e-11 tolerance over O(10²) steps: 1e-8 on direction, and
        // that angle times the ≈ 45 of flight to the escape sphere, 5e-7, on position (measured: ≤ 4.7e-8).
        double angle = (f.Final.Direction - s.Final.Direction).Length(); // the angle, for small angles (acos loses them)
        // The step-by-step run stops at its first step past the sphere; take its line back to the sphere itself.
        Double3 p = s.Final.Position, d = s.Final.Direction;
        double pd = Double3.Dot(p, d), back = pd - Math.Sqrt(pd * pd - (Double3.Dot(p, p) - 40 * 40));
        double gap = (f.Final.Position - (p - d * back)).Length();
        output.WriteLine($"({x0}, {y0}): steps {f.Steps} vs {s.Steps}; direction differs {angle:E2} rad, end point {gap:E2}");
        Assert.True(angle < 1e-8, $"final directions differ by {angle} rad");
        Assert.True(gap < 5e-7, $"final positions differ by {gap}");
        Assert.True(f.Steps * 2 < s.Steps, $"vacuum runs should save most steps: {f.Steps} vs {s.Steps}");

        // Every straight segment that ends inside the scene ends on a medium box's face, where integration resumes.
        var volumes = FieldVolumes.Of(snap);
        foreach (RaySeg seg in fastChain.Segments)
        {
            if (seg.B.Length() >= 40 * (1 - 1e-12)) continue;
            bool straightFromOutside = !volumes.Contains(seg.A) && seg.ChordLength > 0.2 + 1e-9; // longer than any integrated step
            if (straightFromOutside) Assert.True(volumes.Contains(seg.B), $"a vacuum run ended at {seg.B}, outside every medium box");
        }
    }
}
