using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>
/// Dispatch over <see cref="PrimitiveKind"/> by a plain switch (no virtual call), for callers holding
/// primitives in SOA arrays.
/// </summary>
/// <remarks>
/// Usage for a world segment A→B against an entity with maps W = WorldFromLocal, L = LocalFromWorld:
/// o = L.TransformPoint(A), d = L.TransformVector(B − A); on a hit the world point is A + T·(B − A)
/// and the world normal is <see cref="PrimitiveNormals.LocalToWorld"/>(L, hit.LocalNormal).
/// </remarks>
public static class LocalPrimitive
{
    /// <summary>
    /// Intersects the local segment with a primitive of the given kind (see each primitive's contract);
    /// innerRadius is used by <see cref="PrimitiveKind.Disk"/> only.
    /// </summary>
    public static bool Intersect(PrimitiveKind kind, double innerRadius, Double3 origin, Double3 delta,
                                 double tMin, double tMax, out PrimitiveHit hit) => kind switch
    {
        PrimitiveKind.Sphere => UnitSphere.Intersect(origin, delta, tMin, tMax, out hit),
        PrimitiveKind.Box => UnitBox.Intersect(origin, delta, tMin, tMax, out hit),
        PrimitiveKind.Plane => GroundPlane.Intersect(origin, delta, tMin, tMax, out hit),
        PrimitiveKind.Disk => Annulus.Intersect(origin, delta, innerRadius, tMin, tMax, out hit),
        _ => throw new ArgumentOutOfRangeException(nameof(kind), kind, "Unknown primitive kind."),
    };

    /// <summary>Local-space bounds of a primitive kind.</summary>
    public static Aabb3 LocalBounds(PrimitiveKind kind) => kind switch
    {
        PrimitiveKind.Sphere => UnitSphere.LocalBounds,
        PrimitiveKind.Box => UnitBox.LocalBounds,
        PrimitiveKind.Plane => GroundPlane.LocalBounds,
        PrimitiveKind.Disk => Annulus.LocalBounds,
        _ => throw new ArgumentOutOfRangeException(nameof(kind), kind, "Unknown primitive kind."),
    };

    /// <summary>
    /// World bounds for the BVH: the transformed local box, except that an unbounded primitive (the plane)
    /// stays <see cref="Aabb3.Infinite"/> instead of going through 0·∞ = NaN in the corner transform.
    /// </summary>
    public static Aabb3 WorldBounds(PrimitiveKind kind, in Affine3 worldFromLocal)
    {
        Aabb3 local = LocalBounds(kind);
        if (!local.Min.IsFinite() || !local.Max.IsFinite()) return Aabb3.Infinite;
        return worldFromLocal.TransformBox(local);
    }
}
