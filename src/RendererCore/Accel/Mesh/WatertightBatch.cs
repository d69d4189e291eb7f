using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// <see cref="WatertightSegment.Intersect"/> on four leaf slots at once in AVX double lanes, from a
/// struct-of-arrays copy of the corners (laid out by <see cref="IndexOf"/>): group g holds slots 4g … 4g + 3 as nine rows
/// (corner 0 x, y, z, corner 1 x, y, z, corner 2 x, y, z) of four floats.
/// </summary>
/// <remarks>
/// Every lane performs the scalar test's operations in the same order (x86 vector double arithmetic is IEEE
/// per lane, and .NET never contracts a·b + c into an FMA), so a lane's t, u, v and accept bit equal the scalar
/// test's bit for bit. Lanes where an edge function rounds to zero — where the scalar test switches to its
/// exact FMA edges — are redone by the scalar test itself.
/// </remarks>
internal static class WatertightBatch
{
    /// <summary>Floats per group of four slots.</summary>
    public const int GroupFloats = 36;

    /// <summary>Floats for <paramref name="slots"/> leaf slots (whole groups; the last group's spare lanes are never tested).</summary>
    public static int FloatsFor(int slots) => GroupFloats * ((slots + 3) / 4);

    /// <summary>Where coordinate <paramref name="k"/> (0‥8: corner · 3 + axis) of leaf slot <paramref name="slot"/> lives.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static int IndexOf(int slot, int k) => GroupFloats * (slot >> 2) + 4 * k + (slot & 3);

    /// <summary>
    /// Tests the slots of group <paramref name="group"/> selected by <paramref name="lanes"/> with t ∈ [0, <paramref name="tMax"/>];
    /// </summary>
    /// <returns>A bit per accepted lane; t, u, v of every lane in the spans (meaningful only where accepted).</returns>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static uint Intersect4(in WatertightSegment seg, ref float group, uint lanes, double tMax,
        ref double t4, ref double u4, ref double v4)
    {
        int kx = 4 * seg.Kx, ky = 4 * seg.Ky, kz = 4 * seg.Kz;
        Vector256<double> ox = Vector256.Create(seg.Ox), oy = Vector256.Create(seg.Oy), oz = Vector256.Create(seg.Oz);
        Vector256<double> sx = Vector256.Create(seg.Sx), sy = Vector256.Create(seg.Sy);
        Vector256<double> az = Row(ref group, kz) - oz;
        Vector256<double> bz = Row(ref group, 12 + kz) - oz;
        Vector256<double> cz = Row(ref group, 24 + kz) - oz;
        Vector256<double> ax = (Row(ref group, kx) - ox) - sx * az;
        Vector256<double> ay = (Row(ref group, ky) - oy) - sy * az;
        Vector256<double> bx = (Row(ref group, 12 + kx) - ox) - sx * bz;
        Vector256<double> by = (Row(ref group, 12 + ky) - oy) - sy * bz;
        Vector256<double> cx = (Row(ref group, 24 + kx) - ox) - sx * cz;
        Vector256<double> cy = (Row(ref group, 24 + ky) - oy) - sy * cz;
        Vector256<double> eu = cx * by - cy * bx;
        Vector256<double> ev = ax * cy - ay * cx;
        Vector256<double> ew = bx * ay - by * ax;
        Vector256<double> zero = Vector256<double>.Zero;
        Vector256<double> anyZero = Avx.CompareEqual(eu, zero) | Avx.CompareEqual(ev, zero) | Avx.CompareEqual(ew, zero);
        Vector256<double> anyNeg = Avx.CompareLessThan(eu, zero) | Avx.CompareLessThan(ev, zero) | Avx.CompareLessThan(ew, zero);
        Vector256<double> anyPos = Avx.CompareGreaterThan(eu, zero) | Avx.CompareGreaterThan(ev, zero) | Avx.CompareGreaterThan(ew, zero);
        Vector256<double> det = eu + ev + ew;
        Vector256<double> tScaled = (eu * az + ev * bz + ew * cz) * Vector256.Create(seg.Sz);
        Vector256<double> inv = Vector256<double>.One / det;
        Vector256<double> t = tScaled * inv;
        // Accept: edges of one sign, det ≠ 0, 0 ≤ t ≤ tMax (ordered compares: false for NaN).
        Vector256<double> ok = Avx.AndNot(anyNeg & anyPos, Avx.CompareNotEqual(det, zero))
                               & Avx.CompareGreaterThanOrEqual(t, zero) & Avx.CompareLessThanOrEqual(t, Vector256.Create(tMax));
        t.StoreUnsafe(ref t4);
        (ev * inv).StoreUnsafe(ref u4);
        (ew * inv).StoreUnsafe(ref v4);
        uint exact = (uint)Avx.MoveMask(anyZero) & lanes;
        uint accepted = (uint)Avx.MoveMask(ok) & lanes & ~exact;
        while (exact != 0)
        {
            int lane = System.Numerics.BitOperations.TrailingZeroCount(exact);
            exact &= exact - 1;
            if (seg.Intersect(ref Unsafe.Add(ref group, lane), 4, tMax, out Unsafe.Add(ref t4, lane),
                    out Unsafe.Add(ref u4, lane), out Unsafe.Add(ref v4, lane)))
                accepted |= 1u << lane;
        }
        return accepted;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector256<double> Row(ref float group, int offset) =>
        Avx.ConvertToVector256Double(Vector128.LoadUnsafe(ref group, (nuint)offset));
}
