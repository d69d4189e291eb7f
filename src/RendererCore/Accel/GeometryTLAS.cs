using System;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;

namespace XPrimeRay.RendererCore.Accel;

/// <summary>BVH over geometry entities' world boxes (charter §9.1): Pass-2 broadphase for bounded segments.</summary>
public sealed class GeometryTLAS
{
    private readonly AabbBvh _bvh;

    public GeometryTLAS(Aabb3[] entityBounds) { _bvh = AabbBvh.Build(entityBounds); }

    public AabbBvh Bvh => _bvh;

    /// <summary>
    /// Entities whose box overlaps the capsule of <paramref name="radius"/> around a→b (envelope expansion).
    /// Returns the total count, which may exceed the span's length.
    /// </summary>
    public int CollectSegment(Double3 a, Double3 b, double radius, Span<int> output) => _bvh.CollectSegment(a, b, radius, output);
}
