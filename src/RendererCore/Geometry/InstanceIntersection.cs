using System;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry.Primitives;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// The per-instance pieces shared by every internal geometry provider: the analytic chord test, turning a
/// BLAS hit into a world <see cref="GeometryHit"/>, the conservative capsule-touches-surface test, and the
/// tie rule (smaller T, then lower instance index).
/// </summary>
internal static class InstanceIntersection
{
    /// <summary>Chord A→B against analytic instance <paramref name="i"/>.</summary>
    public static bool Analytic(InstanceSOA instances, int i, in RaySeg seg, out GeometryHit hit) =>
        Analytic(instances.Kind[i], instances.ShapeParam[i], in instances.LocalFromWorld[i], i, in seg, out hit);

    /// <summary>As above from the instance's values.</summary>
    public static bool Analytic(PrimitiveKind kind, double shapeParam, in Affine3 localFromWorld, int i, in RaySeg seg, out GeometryHit hit)
    {
        Double3 o = localFromWorld.TransformPoint(seg.A);
        Double3 d = localFromWorld.TransformVector(seg.B - seg.A);
        if (!LocalPrimitive.Intersect(kind, shapeParam, o, d, 0, 1, out PrimitiveHit h))
        {
            hit = default;
            return false;
        }
        hit = FromPrimitive(in localFromWorld, i, in seg, in h);
        return true;
    }

    /// <summary>The world hit for a local primitive hit on the instance-space chord (what device kernels call after their own dispatch by kind).</summary>
    public static GeometryHit FromPrimitive(in Affine3 localFromWorld, int i, in RaySeg seg, in PrimitiveHit h) => new()
    {
        T = h.T,
        Position = seg.A + (seg.B - seg.A) * h.T,
        Normal = PrimitiveNormals.LocalToWorld(localFromWorld, h.LocalNormal),
        InstanceIndex = i,
        PrimitiveId = -1,
        U = h.U,
        V = h.V,
    };

    /// <summary>The world hit for a triangle hit found on the instance-space chord (affine maps keep the chord parameter).</summary>
    public static GeometryHit FromMesh(InstanceSOA instances, int i, TriangleMesh mesh, in RaySeg seg, in MeshHit h)
    {
        mesh.TryGetTriangle(h.Triangle, out Double3 v0, out Double3 v1, out Double3 v2);
        return FromMesh(in instances.LocalFromWorld[i], i, v0, v1, v2, in seg, in h);
    }

    /// <summary>As the mesh overload, with the corners read from the BLAS leaf the hit was found in (the same values, in cache).</summary>
    public static GeometryHit FromMesh(InstanceSOA instances, int i, TriangleBvh blas, in RaySeg seg, in MeshHit h)
    {
        blas.Corners(h, out Double3 v0, out Double3 v1, out Double3 v2);
        return FromMesh(in instances.LocalFromWorld[i], i, v0, v1, v2, in seg, in h);
    }

    /// <summary>As above from the hit triangle's corners (the form device kernels call, reading them from the BLAS leaf).</summary>
    public static GeometryHit FromMesh(in Affine3 localFromWorld, int i, Double3 v0, Double3 v1, Double3 v2, in RaySeg seg, in MeshHit h)
    {
        var localNormal = Double3.Cross(v1 - v0, v2 - v0);
        return new GeometryHit
        {
            T = h.T,
            Position = seg.A + (seg.B - seg.A) * h.T,
            Normal = PrimitiveNormals.LocalToWorld(localFromWorld, localNormal),
            InstanceIndex = i,
            PrimitiveId = h.Triangle,
            U = h.U,
            V = h.V,
        };
    }

    /// <summary>Whether <paramref name="hit"/> beats the best so far (smaller T; equal T: lower instance index).</summary>
    public static bool Better(in GeometryHit hit, bool any, in GeometryHit best) =>
        !any || hit.T < best.T || (hit.T == best.T && hit.InstanceIndex < best.InstanceIndex);

    /// <summary>
    /// Conservative: false only if no point of analytic instance <paramref name="i"/>'s surface lies within
    /// <paramref name="radius"/> of the world chord a→b. Tested in local space with the radius grown by the
    /// inverse transform's largest stretch.
    /// </summary>
    public static bool AnalyticCapsuleTouches(InstanceSOA instances, int i, Double3 a, Double3 b, double radius) =>
        AnalyticCapsuleTouches(instances.Kind[i], in instances.LocalFromWorld[i], a, b, radius);

    /// <summary>As above from the instance's kind and inverse transform (the form device kernels call).</summary>
    public static bool AnalyticCapsuleTouches(PrimitiveKind kind, in Affine3 l, Double3 a, Double3 b, double radius)
    {
        Double3 la = l.TransformPoint(a), lb = l.TransformPoint(b);
        double r = CapsuleRadius(in l, la, lb, radius);
        if (kind == PrimitiveKind.Sphere)
        {
            // Surface |x| = 1 within r of the chord iff the chord's nearest point is inside 1 + r and its
            // farthest point (an endpoint: |x| is convex) outside 1 − r.
            double near = DistanceToOrigin(la, lb), far = Math.Max(la.Length(), lb.Length());
            return near <= 1 + r && far >= 1 - r;
        }
        if (kind == PrimitiveKind.Plane) return PlaneWithin(la.Y, lb.Y, r);
        if (kind == PrimitiveKind.Disk) return PlaneWithin(la.Y, lb.Y, r) && Annulus.LocalBounds.OverlapsSegment(la, lb, r);
        return UnitBox.LocalBounds.OverlapsSegment(la, lb, r); // the box: LocalPrimitive.LocalBounds's remaining kind
    }

    /// <summary>The capsule radius in instance space: grown by the inverse map's largest stretch, plus a relative 10⁻¹² for rounding.</summary>
    public static double CapsuleRadius(in Affine3 l, Double3 la, Double3 lb, double radius) =>
        radius * l.MaxStretchBound() * (1 + 1e-12) + 1e-12 * (1 + la.MaxAbsComponent() + lb.MaxAbsComponent());

    /// <summary>Mesh instance: a triangle box (exact float box) of the BLAS overlaps the local capsule.</summary>
    public static bool MeshCapsuleTouches(InstanceSOA instances, int i, TriangleBvh blas, Double3 a, Double3 b, double radius)
    {
        ref readonly Affine3 l = ref instances.LocalFromWorld[i];
        Double3 la = l.TransformPoint(a), lb = l.TransformPoint(b);
        double r = CapsuleRadius(in l, la, lb, radius);
        var first = new FirstVisitor();
        blas.QueryCapsule(la, lb, r, ref first);
        return first.Found;
    }

    /// <summary>Brute-force form of <see cref="MeshCapsuleTouches"/> over every valid triangle.</summary>
    public static bool MeshCapsuleTouchesBruteForce(InstanceSOA instances, int i, TriangleMesh mesh, Double3 a, Double3 b, double radius)
    {
        ref readonly Affine3 l = ref instances.LocalFromWorld[i];
        Double3 la = l.TransformPoint(a), lb = l.TransformPoint(b);
        double r = radius * l.MaxStretchBound() * (1 + 1e-12) + 1e-12 * (1 + la.MaxAbsComponent() + lb.MaxAbsComponent());
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            if (mesh.Classify(t) != TriangleStatus.Valid) continue;
            mesh.TryGetTriangle(t, out Double3 v0, out Double3 v1, out Double3 v2);
            var box = new Aabb3(Double3.Min(v0, Double3.Min(v1, v2)), Double3.Max(v0, Double3.Max(v1, v2)));
            if (box.OverlapsSegment(la, lb, r)) return true;
        }
        return false;
    }

    private static bool PlaneWithin(double ya, double yb, double r) =>
        (ya <= 0 && yb >= 0) || (ya >= 0 && yb <= 0) || Math.Min(Math.Abs(ya), Math.Abs(yb)) <= r;

    private static double DistanceToOrigin(Double3 a, Double3 b)
    {
        Double3 d = b - a;
        double dd = Double3.Dot(d, d);
        double t = dd > 0 ? ScalarMath.Clamp(-Double3.Dot(a, d) / dd, 0, 1) : 0;
        return (a + d * t).Length();
    }

    private struct FirstVisitor : Accel.IBvhVisitor
    {
        public bool Found;
        public bool Visit(int itemIndex) { Found = true; return false; }
    }
}
