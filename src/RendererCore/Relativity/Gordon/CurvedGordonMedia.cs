using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Builds <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/> for a snapshot's fields on a background metric: the
/// cached <see cref="CachedFieldGrid"/> when the snapshot has one (boxes grown by a cell, see
/// <see cref="CurvedMediaSupport.Of"/>), the exact <see cref="FieldSystem"/> otherwise. It does not validate: call
/// <see cref="GordonMedium"/>.From and
/// <see cref="CurvedGordonValidation.Validate{TBackground}(in TBackground, SceneSnapshot, MediumVelocityField, Affine3)"/> first.
/// </summary>
public static class CurvedGordonMedia
{
    /// <summary>Hands <paramref name="consumer"/> the snapshot's media on <paramref name="background"/>.</summary>
    /// <exception cref="SnapshotBuildException">The background's chart is not Cartesian.</exception>
    /// <exception cref="System.ArgumentException"><paramref name="sceneFromChart"/> is not rigid.</exception>
    public static void Run<TBackground, TConsumer>(TBackground background, SceneSnapshot snapshot, MediumVelocityField velocity,
        Affine3 sceneFromChart, TConsumer consumer)
        where TBackground : struct, IMetricField
        where TConsumer : ICurvedGordonConsumer
    {
        var media = CurvedMediaSupport.Of(snapshot);
        if (snapshot.FieldGrid is { } grid)
            consumer.Run(CurvedGordonMetric.Create(background, grid.AsField(), velocity, media, sceneFromChart));
        else
            consumer.Run(CurvedGordonMetric.Create(background, snapshot.FieldSystem, velocity, media, sceneFromChart));
    }

    /// <summary>The exact-index metric of a snapshot's fields (no grid), for callers that need the concrete type.</summary>
    public static CurvedGordonMetric<TBackground, FieldSystem, CurvedMedium> Exact<TBackground>(TBackground background, SceneSnapshot snapshot,
        MediumVelocityField velocity, Affine3 sceneFromChart) where TBackground : struct, IMetricField =>
        CurvedGordonMetric.Create(background, snapshot.FieldSystem, velocity, CurvedMediaSupport.Of(snapshot), sceneFromChart);
}
