using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Tests.TestSupport;

/// <summary>Builds snapshots from field lists and runs the Tier-0 GRIN transport into a recorder.</summary>
public static class TransportHarness
{
    public static SceneSnapshot Snapshot(params FieldSourceDesc[] fields) =>
        SnapshotBuilder.Build(new SceneDescription { Fields = fields });

    /// <summary>
    /// Settings for accuracy tests. Gain 0 and boost 1 make the fixed-step integrators take exactly
    /// <paramref name="step"/> of arc length per step (up to the σ→s conversion at the step start); the
    /// min/max clamps are opened so they never interfere unless asked.
    /// </summary>
    public static TransportSettings Settings(IntegratorKind kind, double step, double tolerance = 1e-10,
        double minStep = 1e-12, double maxStep = 1e3, int collisionEvery = 1, int maxSteps = 1_000_000,
        double escapeRadius = 100) =>
        new(kind, tolerance, step, minStep, maxStep, 0, 1, collisionEvery, maxSteps, escapeRadius);

    /// <summary>Runs one ray through the snapshot's analytic field with a fresh integrator of the given kind.</summary>
    public static TransportResult Trace(SceneSnapshot snapshot, in TransportSettings settings, RayState3 start,
        ref SegmentRecorder sink)
    {
        FieldSystem field = snapshot.FieldSystem;
        var volumes = FieldVolumes.Of(snapshot);
        switch (settings.Integrator)
        {
            case IntegratorKind.Euler: { var i = new Euler<GrinState>(); return GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); }
            case IntegratorKind.Midpoint: { var i = new Midpoint<GrinState>(); return GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); }
            case IntegratorKind.RK4: { var i = new RungeKutta4<GrinState>(); return GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); }
            case IntegratorKind.RKF45: { var i = new RungeKuttaFehlberg45<GrinState>(); return GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); }
            case IntegratorKind.DOPRI5: { var i = new DormandPrince5<GrinState>(); return GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); }
            case IntegratorKind.Verlet: { var i = new StormerVerlet<GrinState>(); return GrinTransport.Advance(in field, ref i, start, in settings, in volumes, ref sink); }
            default: throw new System.ArgumentOutOfRangeException(nameof(settings));
        }
    }

    /// <summary>Convenience: trace and return the recorded segments.</summary>
    public static (TransportResult Result, List<RaySeg> Segments) Trace(SceneSnapshot snapshot, in TransportSettings settings,
        Double3 origin, Double3 direction, double stopAfterLength = double.PositiveInfinity)
    {
        var sink = new SegmentRecorder(stopAfterLength);
        TransportResult r = Trace(snapshot, settings, new RayState3(origin, direction), ref sink);
        return (r, sink.Segments);
    }

    /// <summary>Distance from <paramref name="p"/> to the segment a→b.</summary>
    public static double DistanceToSegment(Double3 p, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = ab.LengthSquared();
        double t = len2 > 0 ? System.Math.Clamp(Double3.Dot(p - a, ab) / len2, 0, 1) : 0;
        return (a + ab * t - p).Length();
    }

    /// <summary>Distance from <paramref name="p"/> to the infinite line through <paramref name="origin"/> along unit <paramref name="dir"/>.</summary>
    public static double DistanceToLine(Double3 p, Double3 origin, Double3 dir)
    {
        Double3 v = p - origin;
        return (v - dir * Double3.Dot(v, dir)).Length();
    }
}
