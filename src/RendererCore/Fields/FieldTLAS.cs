using System;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>BVH over field support boxes (charter §9.1): prunes the fields evaluated at a point.</summary>
public sealed class FieldTLAS
{
    private readonly AabbBvh _bvh;

    public FieldTLAS(Aabb3[] fieldBounds) { _bvh = AabbBvh.Build(fieldBounds); }

    /// <summary>The underlying tree (for statistics and tests).</summary>
    public AabbBvh Bvh => _bvh;

    /// <summary>
    /// Writes the indices of fields whose box contains <paramref name="p"/> into <paramref name="output"/>
    /// and returns how many there are (which may exceed the span's length; then only a prefix was written).
    /// </summary>
    public int CollectPoint(Double3 p, Span<int> output) => _bvh.CollectPoint(p, output);

    /// <summary>Indices of fields whose box overlaps the capsule around a→b; same contract as <see cref="CollectPoint"/>.</summary>
    public int CollectSegment(Double3 a, Double3 b, double radius, Span<int> output) => _bvh.CollectSegment(a, b, radius, output);
}
