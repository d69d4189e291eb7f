using System;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// Broadphase through the GeometryTLAS with the segment's envelope (RadiusBound) and exact narrowphase of
/// the chord against the snapshot's analytic primitives. Ties in T go to the lower instance index, so the
/// answer does not depend on traversal order.
/// </summary>
public readonly struct AnalyticGeometryQuery : IGeometryQueryProvider
{
    /// <summary>Broadphase candidates beyond this are tested by a full scan (correct, slower).</summary>
    private const int MaxCandidates = 128;

    private readonly GeometryTLAS? _tlas;
    private readonly InstanceSOA _instances;
    private readonly int[] _instanceOfEntity;

    public AnalyticGeometryQuery(SceneSnapshot snapshot)
    {
        _tlas = snapshot.GeometryTLAS;
        _instances = snapshot.Instances;
        _instanceOfEntity = snapshot.Geometry.InstanceIndex;
    }

    public bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates)
    {
        hit = default;
        candidates = 0;
        if (_tlas is null) return false;
        Span<int> found = stackalloc int[MaxCandidates];
        int count = _tlas.CollectSegment(segment.A, segment.B, segment.RadiusBound, found);
        candidates = count;
        bool any = false;
        double bestT = double.PositiveInfinity;
        if (count > MaxCandidates)
        {
            for (int e = 0; e < _instanceOfEntity.Length; e++) Test(e, segment, ref bestT, ref hit, ref any);
        }
        else
        {
            foreach (int e in found[..count]) Test(e, segment, ref bestT, ref hit, ref any);
        }
        return any;
    }

    private void Test(int entity, in RaySeg seg, ref double bestT, ref GeometryHit best, ref bool any)
    {
        int i = _instanceOfEntity[entity];
        var localFromWorld = _instances.LocalFromWorld[i];
        var o = localFromWorld.TransformPoint(seg.A);
        var d = localFromWorld.TransformVector(seg.B - seg.A);
        if (!LocalPrimitive.Intersect(_instances.Kind[i], _instances.ShapeParam[i], o, d, 0, 1, out PrimitiveHit h)) return;
        if (h.T > bestT || (h.T == bestT && i > best.InstanceIndex)) return;
        bestT = h.T;
        any = true;
        best = new GeometryHit
        {
            T = h.T,
            Position = seg.A + (seg.B - seg.A) * h.T,
            Normal = PrimitiveNormals.LocalToWorld(localFromWorld, h.LocalNormal),
            InstanceIndex = i,
            U = h.U,
            V = h.V,
        };
    }
}
