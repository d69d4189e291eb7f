using System;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// The upward bridge: a GRIN scene's fields integrated as null geodesics of their Gordon metric through
/// <see cref="GeodesicTransport{TMetric, TIntegrator}"/> with DOPRI5, emitting the same RaySeg chains as Tier 0.
/// </summary>
public static class GordonTransportSelector
{
    /// <summary>Hands <paramref name="consumer"/> the Gordon geodesic transport of the snapshot's fields (cached grid when present).</summary>
    public static void Run<TConsumer>(SceneSnapshot snapshot, GordonMedium medium, TConsumer consumer) where TConsumer : ITransportConsumer
    {
        GeodesicSettings s = SettingsOf(snapshot.Render);
        if (snapshot.FieldGrid is { } grid)
            consumer.Run<GeodesicTransport<GordonMetric<FieldGridIndex, MediumVelocityField, FieldVolumes>, DormandPrince5<RayState4>>, GeodesicSegmentStart>(
                new(new(grid.AsField(), medium.Velocity), s));
        else
            // Exact n lets the media boxes bound where ĝ differs from η (the sampled grid's n is not exactly 1 outside).
            consumer.Run<GeodesicTransport<GordonMetric<FieldSystem, MediumVelocityField, FieldVolumes>, DormandPrince5<RayState4>>, GeodesicSegmentStart>(
                new(new(snapshot.FieldSystem, medium.Velocity, FieldVolumes.Of(snapshot)), s));
    }

    /// <summary>
    /// Geodesic settings from the Tier-0 render settings: the same tolerance, step bounds (λ ≈ arc length, as the
    /// launch has unit spatial k), step count and escape radius; past-directed rays (traced back from the camera,
    /// so moving media drag light the physical way); no radius cap (GRIN scenes bound steps by MaxStepLength); the null
    /// projection after every step when the scene's constraint projection is on.
    /// </summary>
    public static GeodesicSettings SettingsOf(RenderSettingsDesc r)
    {
        double maxStep = Math.Max(r.MaxStepLength, r.StepLength);
        return new GeodesicSettings(tolerance: r.Tolerance, initialStep: r.StepLength, minStep: Math.Min(1e-10, r.StepLength),
            maxStep: maxStep, maxStepFractionOfRadius: 0, maxSteps: r.MaxSteps, escapeRadius: r.EscapeRadius,
            projectEverySteps: r.ConstraintProjection ? 1 : 0, timeDirection: -1);
    }
}
