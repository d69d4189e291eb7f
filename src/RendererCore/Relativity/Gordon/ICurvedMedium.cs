using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// What <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/> reads besides n: the medium's velocity, its
/// support boxes in scene coordinates and the rigid chart ↔ scene map (the metric's placement). Struct implementations
/// only: <see cref="CurvedMedium"/> over the CPU's arrays (one reference, so the metric stays small to copy),
/// <see cref="FlatCurvedMedium{TBoxes, TRegions}"/> over flat (device) buffers.
/// </summary>
public interface ICurvedMedium : IMediumVelocity
{
    /// <summary>Whether the chart is placed other than at the origin with its axis on +z (else the maps are the identity).</summary>
    bool IsPlaced { get; }

    /// <summary>Chart point to scene point.</summary>
    Double3 PointToScene(Double3 p);

    /// <summary>Chart vector to scene vector.</summary>
    Double3 VectorToScene(Double3 v);

    /// <summary>Scene vector to chart vector.</summary>
    Double3 VectorToMetric(Double3 v);

    /// <summary>True inside some medium box (scene coordinates), outside which n ≡ 1.</summary>
    bool Contains(Double3 p);

    /// <summary>Smallest t ≥ 0 at which p + t·d (unit d) enters a medium box; +∞ if none lies ahead.</summary>
    double EntryDistance(Double3 p, Double3 d);
}
