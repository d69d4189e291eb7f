using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// The internal two-level BVH: GeometryTLAS broadphase over instance world boxes with the segment's capsule
/// (chord + RadiusBound), then per candidate instance either the exact analytic chord test or the chord mapped
/// into instance space and <see cref="TriangleBvh.ClosestHit"/> on the mesh's BLAS. Ties in T go to the lower
/// instance index (within a mesh, the BLAS's lowest triangle), so the answer does not depend on traversal order
/// and equals <see cref="OfflineMeshQueryProvider"/>'s.
/// </summary>
public readonly struct BVHGeometryQueryProvider : IGeometryQueryProvider
{
    /// <summary>Broadphase candidates beyond this are tested by a full scan (correct, slower).</summary>
    private const int MaxCandidates = 128;

    private readonly GeometryTLAS? _tlas;
    private readonly InstanceSOA _instances;
    private readonly int[] _instanceOfEntity;
    private readonly TriangleBvh[] _meshes;

    public BVHGeometryQueryProvider(SceneSnapshot snapshot)
    {
        _tlas = snapshot.GeometryTLAS;
        _instances = snapshot.Instances;
        _instanceOfEntity = snapshot.Geometry.InstanceIndex;
        _meshes = snapshot.Meshes;
    }

    // SkipLocalsInit: the candidate buffer is read only where CollectSegment wrote it; zeroing its 512 bytes was per query.
    [SkipLocalsInit]
    public bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates)
    {
        hit = default;
        candidates = 0;
        if (_tlas is null) return false;
        Span<int> found = stackalloc int[MaxCandidates];
        int count = _tlas.CollectSegment(segment.A, segment.B, segment.RadiusBound, found);
        candidates = count;
        bool any = false;
        if (count > MaxCandidates)
        {
            for (int e = 0; e < _instanceOfEntity.Length; e++) Test(_instanceOfEntity[e], segment, ref hit, ref any);
        }
        else
        {
            foreach (int e in found[..count]) Test(_instanceOfEntity[e], segment, ref hit, ref any);
        }
        return any;
    }

    [SkipLocalsInit]
    public bool CapsuleTouchesSurface(in RaySeg segment)
    {
        if (_tlas is null) return false;
        Span<int> found = stackalloc int[MaxCandidates];
        int count = _tlas.CollectSegment(segment.A, segment.B, segment.RadiusBound, found);
        if (count > MaxCandidates)
        {
            for (int e = 0; e < _instanceOfEntity.Length; e++)
                if (Touches(_instanceOfEntity[e], segment)) return true;
            return false;
        }
        foreach (int e in found[..count])
            if (Touches(_instanceOfEntity[e], segment)) return true;
        return false;
    }

    private bool Touches(int i, in RaySeg seg) => _instances.Kind[i] == PrimitiveKind.Mesh
        ? InstanceIntersection.MeshCapsuleTouches(_instances, i, _meshes[_instances.MeshId[i]], seg.A, seg.B, seg.RadiusBound)
        : InstanceIntersection.AnalyticCapsuleTouches(_instances, i, seg.A, seg.B, seg.RadiusBound);

    private void Test(int i, in RaySeg seg, ref GeometryHit best, ref bool any)
    {
        GeometryHit h;
        if (_instances.Kind[i] == PrimitiveKind.Mesh)
        {
            TriangleBvh blas = _meshes[_instances.MeshId[i]];
            ref readonly var localFromWorld = ref _instances.LocalFromWorld[i];
            if (!blas.ClosestHit(localFromWorld.TransformPoint(seg.A), localFromWorld.TransformPoint(seg.B), out MeshHit mh)) return;
            h = InstanceIntersection.FromMesh(_instances, i, blas, seg, mh);
        }
        else if (!InstanceIntersection.Analytic(_instances, i, seg, out h)) return;
        if (!InstanceIntersection.Better(h, any, best)) return;
        best = h;
        any = true;
    }
}
