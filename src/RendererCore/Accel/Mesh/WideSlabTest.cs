using System;
using System.Numerics;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// The slab test of <see cref="SlabTest"/> against the eight child boxes of one <see cref="WideBvh"/> node at once:
/// AVX-512 (eight double lanes), AVX (two halves of four) or a scalar loop, all computing the same numbers.
/// </summary>
/// <remarks>
/// Each lane computes exactly what <see cref="SlabTest.Hit"/> computes for that child's box — the same pad, the
/// same origins (o ± pad), the same (plane − origin)·(1/d) in double on the exact float planes — so a box passes
/// here iff it passes the binary tree's test, and the wide tree inherits that test's conservativeness. The near
/// plane of each axis is picked by the direction's sign once per segment (a float offset into the node), so no
/// per-lane min/max of the two planes is needed. Empty lanes hold the box [+∞, −∞], which yields t_near = +∞ and
/// t_far = −∞ for either sign (never NaN: 1/d is finite and non-zero).
/// </remarks>
internal readonly struct WideSlabTest
{
    private readonly double _ix, _iy, _iz;
    private readonly double _nx, _ny, _nz; // origins for the near planes
    private readonly double _fx, _fy, _fz; // origins for the far planes
    // Float offsets of each axis's near and far plane rows in a node (WideBvh.NodeFloats layout).
    private readonly int _nearX, _nearY, _nearZ, _farX, _farY, _farZ;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public WideSlabTest(Double3 a, Double3 b, double sceneScale)
    {
        Double3 d = b - a;
        double pad = SlabTest.RelativePad * Math.Max(sceneScale, Math.Max(a.MaxAbsComponent(), b.MaxAbsComponent()));
        Axis(a.X, d.X, pad, 0, out _ix, out _nx, out _fx, out _nearX, out _farX);
        Axis(a.Y, d.Y, pad, 1, out _iy, out _ny, out _fy, out _nearY, out _farY);
        Axis(a.Z, d.Z, pad, 2, out _iz, out _nz, out _fz, out _nearZ, out _farZ);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Axis(double o, double d, double pad, int axis,
        out double inv, out double near, out double far, out int nearRow, out int farRow)
    {
        if (d == 0 || double.IsNaN(d)) d = 1e-300; // as SlabTest: finite 1/d, NaN-free products
        inv = 1.0 / d;
        bool positive = inv > 0;
        near = positive ? o + pad : o - pad;
        far = positive ? o - pad : o + pad;
        int minRow = WideBvh.Width * axis, maxRow = WideBvh.Width * (axis + 3);
        nearRow = positive ? minRow : maxRow;
        farRow = positive ? maxRow : minRow;
    }

    /// <summary>
    /// Tests the eight child boxes of the node whose first float is <paramref name="node"/> within [0, <paramref name="tMax"/>].
    /// </summary>
    /// <returns>A bit per child whose padded box is hit; every lane's entry t is written to <paramref name="tNear"/>.</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public uint Hit8(ref float node, double tMax, ref double tNear)
    {
        if (Avx512F.IsSupported) return Hit8Avx512(ref node, tMax, ref tNear);
        if (Avx.IsSupported) return Hit8Avx(ref node, tMax, ref tNear);
        return Hit8Scalar(ref node, tMax, ref tNear);
    }

    /// <summary><see cref="Hit8"/> lane by lane (the fallback without AVX; tests compare the vector paths with it).</summary>
    internal uint Hit8Scalar(ref float node, double tMax, ref double tNear)
    {
        uint mask = 0;
        for (int i = 0; i < WideBvh.Width; i++)
        {
            double tnx = (Unsafe.Add(ref node, _nearX + i) - _nx) * _ix;
            double tfx = (Unsafe.Add(ref node, _farX + i) - _fx) * _ix;
            double tny = (Unsafe.Add(ref node, _nearY + i) - _ny) * _iy;
            double tfy = (Unsafe.Add(ref node, _farY + i) - _fy) * _iy;
            double tnz = (Unsafe.Add(ref node, _nearZ + i) - _nz) * _iz;
            double tfz = (Unsafe.Add(ref node, _farZ + i) - _fz) * _iz;
            double tn = Math.Max(Math.Max(tnx, tny), Math.Max(tnz, 0));
            double tf = Math.Min(Math.Min(tfx, tfy), Math.Min(tfz, tMax));
            Unsafe.Add(ref tNear, i) = tn;
            if (tn <= tf) mask |= 1u << i;
        }
        return mask;
    }

    /// <summary><see cref="Hit8"/> in eight AVX-512 lanes (callers check <see cref="Avx512F.IsSupported"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal uint Hit8Avx512(ref float node, double tMax, ref double tNear)
    {
        Vector512<double> tnx = Plane8(ref node, _nearX, _nx, _ix), tfx = Plane8(ref node, _farX, _fx, _ix);
        Vector512<double> tny = Plane8(ref node, _nearY, _ny, _iy), tfy = Plane8(ref node, _farY, _fy, _iy);
        Vector512<double> tnz = Plane8(ref node, _nearZ, _nz, _iz), tfz = Plane8(ref node, _farZ, _fz, _iz);
        // x86 max/min (not Vector512.Max's IEEE maximum): every input is a non-NaN number or ±∞.
        Vector512<double> tn = Avx512F.Max(Avx512F.Max(tnx, tny), Avx512F.Max(tnz, Vector512<double>.Zero));
        Vector512<double> tf = Avx512F.Min(Avx512F.Min(tfx, tfy), Avx512F.Min(tfz, Vector512.Create(tMax)));
        tn.StoreUnsafe(ref tNear);
        return (uint)Avx512F.CompareLessThanOrEqual(tn, tf).ExtractMostSignificantBits();
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector512<double> Plane8(ref float node, int row, double origin, double inv) =>
        Avx512F.Multiply(Avx512F.Subtract(Avx512F.ConvertToVector512Double(Vector256.LoadUnsafe(ref node, (nuint)row)),
            Vector512.Create(origin)), Vector512.Create(inv));

    /// <summary><see cref="Hit8"/> as two halves of four AVX lanes (callers check <see cref="Avx.IsSupported"/>).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal uint Hit8Avx(ref float node, double tMax, ref double tNear) =>
        Hit4Avx(ref node, 0, tMax, ref tNear) | Hit4Avx(ref node, 4, tMax, ref tNear) << 4;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private uint Hit4Avx(ref float node, int lane, double tMax, ref double tNear)
    {
        Vector256<double> tnx = Plane4(ref node, _nearX + lane, _nx, _ix), tfx = Plane4(ref node, _farX + lane, _fx, _ix);
        Vector256<double> tny = Plane4(ref node, _nearY + lane, _ny, _iy), tfy = Plane4(ref node, _farY + lane, _fy, _iy);
        Vector256<double> tnz = Plane4(ref node, _nearZ + lane, _nz, _iz), tfz = Plane4(ref node, _farZ + lane, _fz, _iz);
        Vector256<double> tn = Avx.Max(Avx.Max(tnx, tny), Avx.Max(tnz, Vector256<double>.Zero));
        Vector256<double> tf = Avx.Min(Avx.Min(tfx, tfy), Avx.Min(tfz, Vector256.Create(tMax)));
        tn.StoreUnsafe(ref tNear, (nuint)lane);
        return (uint)Avx.MoveMask(Avx.CompareLessThanOrEqual(tn, tf));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<double> Plane4(ref float node, int row, double origin, double inv) =>
        Avx.Multiply(Avx.Subtract(Avx.ConvertToVector256Double(Vector128.LoadUnsafe(ref node, (nuint)row)),
            Vector256.Create(origin)), Vector256.Create(inv));
}
