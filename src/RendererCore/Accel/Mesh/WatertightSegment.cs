using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// The per-segment set-up of the watertight ray/triangle test of Woop, Benthin and Wald (JCGT 2013):
/// translate to the segment start, permute axes so the dominant direction is z, shear so the direction
/// becomes (0, 0, 1). Edge functions of the projected triangle are then 2×2 determinants of vertex
/// coordinates; an edge shared by two triangles gets exactly opposite values in both, so a segment
/// crossing a mesh can never pass between them.
/// </summary>
/// <remarks>
/// Everything runs in double on float vertices (exact conversions). Where an edge function rounds to exactly
/// zero, its sign is recomputed exactly with FMA error terms instead of the paper's float→double fallback:
/// a zero then means the segment really meets the edge (in the transformed coordinates), which both
/// neighbours accept.
/// </remarks>
internal readonly struct WatertightSegment
{
    public readonly double Ox, Oy, Oz;
    public readonly int Kx, Ky, Kz;
    public readonly double Sx, Sy, Sz;

    public WatertightSegment(Double3 a, Double3 b)
    {
        Double3 d = b - a;
        double ax = Math.Abs(d.X), ay = Math.Abs(d.Y), az = Math.Abs(d.Z);
        int kz = ax >= ay ? (ax >= az ? 0 : 2) : (ay >= az ? 1 : 2);
        int kx = kz == 2 ? 0 : kz + 1;
        int ky = kx == 2 ? 0 : kx + 1;
        if (d[kz] < 0) (kx, ky) = (ky, kx); // keep the winding, so front faces keep one sign
        Kx = kx; Ky = ky; Kz = kz;
        Ox = a[kx]; Oy = a[ky]; Oz = a[kz];
        // A zero-length segment gives Sz = ∞ and NaN shears: every test then fails, which is right for a point.
        Sz = 1.0 / d[kz];
        Sx = d[kx] * Sz;
        Sy = d[ky] * Sz;
    }

    /// <summary>
    /// Tests the triangle whose nine coordinates (corner 0 x, y, z, corner 1 …, corner 2 …) are
    /// p[0], p[stride], …, p[8·stride] for a hit with t ∈ [0, <paramref name="tMax"/>].
    /// </summary>
    /// <returns>True with t and the barycentric weights of corners 1 and 2.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public bool Intersect(ref float p, int stride, double tMax, out double t, out double u, out double v)
    {
        int kx = stride * Kx, ky = stride * Ky, kz = stride * Kz, c1 = 3 * stride, c2 = 6 * stride;
        double az = Unsafe.Add(ref p, kz) - Oz;
        double bz = Unsafe.Add(ref p, c1 + kz) - Oz;
        double cz = Unsafe.Add(ref p, c2 + kz) - Oz;
        double ax = (Unsafe.Add(ref p, kx) - Ox) - Sx * az;
        double ay = (Unsafe.Add(ref p, ky) - Oy) - Sy * az;
        double bx = (Unsafe.Add(ref p, c1 + kx) - Ox) - Sx * bz;
        double by = (Unsafe.Add(ref p, c1 + ky) - Oy) - Sy * bz;
        double cx = (Unsafe.Add(ref p, c2 + kx) - Ox) - Sx * cz;
        double cy = (Unsafe.Add(ref p, c2 + ky) - Oy) - Sy * cz;
        return Finish(ax, ay, az, bx, by, bz, cx, cy, cz, tMax, out t, out u, out v);
    }

    /// <summary>
    /// <see cref="Intersect"/> on corners passed by value (no unsafe reads: the form GPU kernels run); the same arithmetic, so
    /// the same t, u, v and verdict bit for bit.
    /// </summary>
    public bool IntersectCorners(float x0, float y0, float z0, float x1, float y1, float z1, float x2, float y2, float z2, double tMax,
        out double t, out double u, out double v)
    {
        double az = Pick(Kz, x0, y0, z0) - Oz;
        double bz = Pick(Kz, x1, y1, z1) - Oz;
        double cz = Pick(Kz, x2, y2, z2) - Oz;
        double ax = (Pick(Kx, x0, y0, z0) - Ox) - Sx * az;
        double ay = (Pick(Ky, x0, y0, z0) - Oy) - Sy * az;
        double bx = (Pick(Kx, x1, y1, z1) - Ox) - Sx * bz;
        double by = (Pick(Ky, x1, y1, z1) - Oy) - Sy * bz;
        double cx = (Pick(Kx, x2, y2, z2) - Ox) - Sx * cz;
        double cy = (Pick(Ky, x2, y2, z2) - Oy) - Sy * cz;
        return Finish(ax, ay, az, bx, by, bz, cx, cy, cz, tMax, out t, out u, out v);
    }

    private static float Pick(int axis, float x, float y, float z) => axis == 0 ? x : axis == 1 ? y : z;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool Finish(double ax, double ay, double az, double bx, double by, double bz, double cx, double cy, double cz,
        double tMax, out double t, out double u, out double v)
    {
        // Edge functions of the oriented edges C→B, A→C, B→A: P.x·Q.y − P.y·Q.x for edge P→Q.
        double eu = cx * by - cy * bx;
        double ev = ax * cy - ay * cx;
        double ew = bx * ay - by * ax;
        if (eu == 0 || ev == 0 || ew == 0)
        {
            eu = ExactEdge(cx, by, cy, bx);
            ev = ExactEdge(ax, cy, ay, cx);
            ew = ExactEdge(bx, ay, by, ax);
        }
        t = u = v = 0;
        if ((eu < 0 || ev < 0 || ew < 0) && (eu > 0 || ev > 0 || ew > 0)) return false;
        double det = eu + ev + ew;
        if (det == 0) return false;
        double tScaled = (eu * az + ev * bz + ew * cz) * Sz;
        double inv = 1.0 / det;
        double tt = tScaled * inv;
        if (!(tt >= 0 && tt <= tMax)) return false; // also rejects NaN
        t = tt;
        u = ev * inv;
        v = ew * inv;
        return true;
    }

    /// <summary>
    /// x·y − z·w with the right sign even when the rounded difference is zero: then x·y and z·w rounded to
    /// the same double, and the difference of their exact FMA rounding errors decides (zero only if exact).
    /// Swapping the two products negates the result exactly, which is what keeps shared edges consistent.
    /// </summary>
    private static double ExactEdge(double x, double y, double z, double w)
    {
        double p = x * y, q = z * w;
        double d = p - q;
        if (d != 0) return d;
        return Math.FusedMultiplyAdd(x, y, -p) - Math.FusedMultiplyAdd(z, w, -q);
    }
}
