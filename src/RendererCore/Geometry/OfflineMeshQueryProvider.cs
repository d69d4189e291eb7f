using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// Brute-force reference provider for headless regression: every instance, and for meshes every triangle
/// (<see cref="WatertightTriangle.Intersect(Common.Double3, Common.Double3, TriangleMesh, int, double, out double, out double, out double)"/>
/// on the instance-space chord), no TLAS and no BLAS. Same tie rules as <see cref="BVHGeometryQueryProvider"/>:
/// smaller T, then lower instance index, then lower triangle index. O(instances × triangles) per segment.
/// </summary>
public readonly struct OfflineMeshQueryProvider : IGeometryQueryProvider
{
    private readonly InstanceSOA _instances;
    private readonly TriangleMesh[] _meshes;

    public OfflineMeshQueryProvider(SceneSnapshot snapshot)
    {
        _instances = snapshot.Instances;
        _meshes = System.Array.ConvertAll(snapshot.Meshes, b => b.Mesh);
    }

    public bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates)
    {
        hit = default;
        candidates = _instances.Count;
        bool any = false;
        for (int i = 0; i < _instances.Count; i++)
        {
            GeometryHit h;
            if (_instances.Kind[i] == PrimitiveKind.Mesh)
            {
                if (!MeshClosest(i, segment, out h)) continue;
            }
            else if (!InstanceIntersection.Analytic(_instances, i, segment, out h)) continue;
            if (!InstanceIntersection.Better(h, any, hit)) continue;
            hit = h;
            any = true;
        }
        return any;
    }

    public bool CapsuleTouchesSurface(in RaySeg segment)
    {
        for (int i = 0; i < _instances.Count; i++)
        {
            bool touches = _instances.Kind[i] == PrimitiveKind.Mesh
                ? InstanceIntersection.MeshCapsuleTouchesBruteForce(_instances, i, _meshes[_instances.MeshId[i]], segment.A, segment.B, segment.RadiusBound)
                : InstanceIntersection.AnalyticCapsuleTouches(_instances, i, segment.A, segment.B, segment.RadiusBound);
            if (touches) return true;
        }
        return false;
    }

    private bool MeshClosest(int i, in RaySeg seg, out GeometryHit hit)
    {
        TriangleMesh mesh = _meshes[_instances.MeshId[i]];
        ref readonly var localFromWorld = ref _instances.LocalFromWorld[i];
        var a = localFromWorld.TransformPoint(seg.A);
        var b = localFromWorld.TransformPoint(seg.B);
        int bestTri = -1;
        double bestT = 0, bu = 0, bv = 0;
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            if (!WatertightTriangle.Intersect(a, b, mesh, t, 1.0, out double tt, out double u, out double v)) continue;
            if (bestTri >= 0 && tt >= bestT) continue;
            bestTri = t; bestT = tt; bu = u; bv = v;
        }
        hit = bestTri >= 0 ? InstanceIntersection.FromMesh(_instances, i, mesh, seg, new MeshHit(bestTri, bestT, bu, bv)) : default;
        return bestTri >= 0;
    }
}
