using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// The ray sampler of a scene of several universes (charter §15.2's IRaySampler): each segment is tested against the
/// two-level BVH of the universe it lies in (<see cref="RaySeg.Universe"/>); hits keep that universe's instance numbering.
/// </summary>
public readonly struct AtlasGeometryQueryProvider : IGeometryQueryProvider
{
    private readonly BVHGeometryQueryProvider[] _universes;

    /// <param name="root">A snapshot with an <see cref="SceneSnapshot.Atlas"/> (without one: its own geometry only).</param>
    public AtlasGeometryQueryProvider(SceneSnapshot root)
    {
        int count = root.Atlas?.UniverseCount ?? 1;
        _universes = new BVHGeometryQueryProvider[count];
        for (int u = 0; u < count; u++) _universes[u] = new BVHGeometryQueryProvider(root.Atlas?.Universe(root, u) ?? root);
    }

    public bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates) => _universes[segment.Universe].ClosestHit(in segment, out hit, out candidates);

    public bool CapsuleTouchesSurface(in RaySeg segment) => _universes[segment.Universe].CapsuleTouchesSurface(in segment);
}
