using ILGPU;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>
/// <see cref="BVHGeometryQueryProvider.ClosestHit"/> as kernel code over a <see cref="DeviceGeometry"/>: the TLAS walked on a
/// fixed stack in local memory with the CPU's capsule predicate (<see cref="Aabb3.OverlapsSegment"/>: unbounded items first,
/// then the tree), every candidate tested as the CPU tests it (the chord mapped into instance space and
/// <see cref="BlasTraversal"/> for meshes, <see cref="InstanceIntersection"/>'s analytic test otherwise), the best kept by
/// <see cref="InstanceIntersection.Better"/>. The candidates are exactly the CPU broadphase's and the tie rule makes the answer
/// independent of visiting order, so hit, T, normal and candidate count are the CPU's.
/// </summary>
public static class DeviceGeometryQuery
{
    /// <summary>The closest hit on the chord of <paramref name="segment"/>; <paramref name="candidates"/> receives the broadphase count.</summary>
    public static bool ClosestHit(in DeviceGeometry g, in RaySeg segment, out GeometryHit hit, out int candidates)
    {
        hit = default;
        candidates = 0;
        if (g.HasTlas == 0) return false;
        Double3 a = segment.A, b = segment.B;
        double radius = segment.RadiusBound;
        bool any = false;
        for (int k = 0; k < g.UnboundedBoxes.Length; k++)
            if (g.UnboundedBoxes[k].OverlapsSegment(a, b, radius)) { candidates++; Test(in g, g.InstanceOfEntity[g.UnboundedItems[k]], in segment, ref hit, ref any); }
        if (g.TlasNodes.Length == 0 || !g.TlasNodes[0].Bounds.OverlapsSegment(a, b, radius)) return any;
        ArrayView<int> stack = LocalMemory.Allocate<int>(AabbBvh.MaxDepth);
        int sp = 0, current = 0;
        while (true)
        {
            BvhNode node = g.TlasNodes[current];
            bool descended = false;
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                    if (g.SlotBoxes[s].OverlapsSegment(a, b, radius)) { candidates++; Test(in g, g.InstanceOfEntity[g.SlotItems[s]], in segment, ref hit, ref any); }
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = g.TlasNodes[left].Bounds.OverlapsSegment(a, b, radius), hitR = g.TlasNodes[left + 1].Bounds.OverlapsSegment(a, b, radius);
                if (hitL && hitR) { stack[sp++] = left + 1; current = left; descended = true; }
                else if (hitL) { current = left; descended = true; }
                else if (hitR) { current = left + 1; descended = true; }
            }
            if (descended) continue;
            if (sp == 0) return any;
            current = stack[--sp];
        }
    }

    /// <summary>
    /// <see cref="BVHGeometryQueryProvider.CapsuleTouchesSurface"/> on the device: conservative, false only if no surface lies
    /// within <see cref="RaySeg.RadiusBound"/> of the chord; the same candidates and the same per-instance tests as the CPU.
    /// </summary>
    public static bool CapsuleTouchesSurface(in DeviceGeometry g, in RaySeg segment)
    {
        if (g.HasTlas == 0) return false;
        Double3 a = segment.A, b = segment.B;
        double radius = segment.RadiusBound;
        for (int k = 0; k < g.UnboundedBoxes.Length; k++)
            if (g.UnboundedBoxes[k].OverlapsSegment(a, b, radius) && Touches(in g, g.InstanceOfEntity[g.UnboundedItems[k]], in segment)) return true;
        if (g.TlasNodes.Length == 0 || !g.TlasNodes[0].Bounds.OverlapsSegment(a, b, radius)) return false;
        ArrayView<int> stack = LocalMemory.Allocate<int>(AabbBvh.MaxDepth);
        int sp = 0, current = 0;
        while (true)
        {
            BvhNode node = g.TlasNodes[current];
            bool descended = false;
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                    if (g.SlotBoxes[s].OverlapsSegment(a, b, radius) && Touches(in g, g.InstanceOfEntity[g.SlotItems[s]], in segment)) return true;
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = g.TlasNodes[left].Bounds.OverlapsSegment(a, b, radius), hitR = g.TlasNodes[left + 1].Bounds.OverlapsSegment(a, b, radius);
                if (hitL && hitR) { stack[sp++] = left + 1; current = left; descended = true; }
                else if (hitL) { current = left; descended = true; }
                else if (hitR) { current = left + 1; descended = true; }
            }
            if (descended) continue;
            if (sp == 0) return false;
            current = stack[--sp];
        }
    }

    private static bool Touches(in DeviceGeometry g, int i, in RaySeg seg)
    {
        Affine3 l = g.LocalFromWorld[i];
        if (g.Kind[i] != PrimitiveKind.Mesh) return InstanceIntersection.AnalyticCapsuleTouches(g.Kind[i], in l, seg.A, seg.B, seg.RadiusBound);
        Double3 la = l.TransformPoint(seg.A), lb = l.TransformPoint(seg.B);
        DeviceBlas blas = g.Blas(g.MeshId[i]);
        return BlasTraversal.AnyCapsule(in blas, la, lb, InstanceIntersection.CapsuleRadius(in l, la, lb, seg.RadiusBound));
    }

    /// <summary><see cref="LocalPrimitive.Intersect"/>'s dispatch on t ∈ [0, 1] without its throwing default arm (kernels cannot throw; kinds come from the snapshot).</summary>
    private static bool IntersectPrimitive(PrimitiveKind kind, double shapeParam, Double3 o, Double3 d, out PrimitiveHit hit)
    {
        if (kind == PrimitiveKind.Sphere) return UnitSphere.Intersect(o, d, 0, 1, out hit);
        if (kind == PrimitiveKind.Box) return UnitBox.Intersect(o, d, 0, 1, out hit);
        if (kind == PrimitiveKind.Plane) return GroundPlane.Intersect(o, d, 0, 1, out hit);
        if (kind == PrimitiveKind.Disk) return Annulus.Intersect(o, d, shapeParam, 0, 1, out hit);
        hit = default;
        return false;
    }

    private static void Test(in DeviceGeometry g, int i, in RaySeg seg, ref GeometryHit best, ref bool any)
    {
        GeometryHit h;
        Affine3 localFromWorld = g.LocalFromWorld[i];
        if (g.Kind[i] == PrimitiveKind.Mesh)
        {
            DeviceBlas blas = g.Blas(g.MeshId[i]);
            if (!BlasTraversal.ClosestHit(in blas, localFromWorld.TransformPoint(seg.A), localFromWorld.TransformPoint(seg.B), out MeshHit mh, out int slot)) return;
            h = InstanceIntersection.FromMesh(in localFromWorld, i, BlasTraversal.Corner(in blas, slot, 0), BlasTraversal.Corner(in blas, slot, 1),
                BlasTraversal.Corner(in blas, slot, 2), in seg, in mh);
        }
        else
        {
            Double3 o = localFromWorld.TransformPoint(seg.A), d = localFromWorld.TransformVector(seg.B - seg.A);
            if (!IntersectPrimitive(g.Kind[i], g.ShapeParam[i], o, d, out PrimitiveHit ph)) return;
            h = InstanceIntersection.FromPrimitive(in localFromWorld, i, in seg, in ph);
        }
        if (!InstanceIntersection.Better(h, any, best)) return;
        best = h;
        any = true;
    }
}
