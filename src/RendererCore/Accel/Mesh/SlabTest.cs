using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Per-segment set-up of a conservative slab test against the float boxes of <see cref="BlasNode"/>, in double: AVX where
/// the CPU has it, otherwise <see cref="SlabPlanes"/> (the scalar form GPU kernels run), with the same numbers.
/// </summary>
/// <remarks>
/// Every box is grown by <c>pad</c> on each side (folded into per-axis near/far origins, so it costs nothing
/// per node). The pad, a fixed fraction of the scene scale, dominates both the slab test's own rounding (the
/// 1 + 2γ argument of Ize's "Robust BVH Ray Traversal") and the few-ulp lateral slack of the watertight
/// triangle test, so a triangle the triangle test accepts is never culled by its ancestors' boxes. Zero
/// direction components are replaced by a tiny positive value, which keeps 1/d finite and the products NaN-free.
/// </remarks>
internal readonly struct SlabTest
{
    /// <summary>Box growth as a fraction of max(|A|∞, |B|∞, mesh scale): ≈ 10⁻⁹, about 4·10⁶ ulps of double.</summary>
    public const double RelativePad = 1.0 / (1L << 30);

    private readonly SlabPlanes _planes;
    // AVX path: lanes x, y, z, and a dead lane whose inverse is 0 (so it yields t = 0, the t ≥ 0 clamp).
    private readonly Vector256<double> _inv, _minOrigin, _maxOrigin;

    public SlabTest(Double3 a, Double3 b, double sceneScale)
    {
        _planes = new SlabPlanes(a, b, sceneScale);
        double pad = _planes.Pad;
        // Min planes are grown by −pad, max planes by +pad, whatever the direction's sign.
        _inv = Vector256.Create(_planes.Ix, _planes.Iy, _planes.Iz, 0);
        _minOrigin = Vector256.Create(a.X + pad, a.Y + pad, a.Z + pad, 0);
        _maxOrigin = Vector256.Create(a.X - pad, a.Y - pad, a.Z - pad, 0);
    }

    /// <summary>Whether the padded box meets the segment within [0, <paramref name="tMax"/>]; entry parameter out.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public bool Hit(ref BlasNode node, double tMax, out double tNear)
    {
        if (Avx.IsSupported) return HitAvx(ref node, tMax, out tNear);
        return _planes.Hit(in node, tMax, out tNear);
    }

    /// <summary>
    /// Same numbers as the scalar path: t at the min plane (min − (o + pad))·inv and at the max plane
    /// (max − (o − pad))·inv, ordered by min/max instead of by the direction's sign (equivalent, since rounding
    /// is monotone). The int lanes of the node are masked to +0 before widening (no denormal inputs).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool HitAvx(ref BlasNode node, double tMax, out double tNear)
    {
        ref float f = ref Unsafe.As<BlasNode, float>(ref node);
        Vector128<float> keep = Vector128.Create(-1, -1, -1, 0).AsSingle();
        Vector128<float> lo = Sse.And(Vector128.LoadUnsafe(ref f), keep);
        Vector128<float> hi = Sse.And(Vector128.LoadUnsafe(ref f, 4), keep);
        Vector256<double> t0 = Avx.Multiply(Avx.Subtract(Avx.ConvertToVector256Double(lo), _minOrigin), _inv);
        Vector256<double> t1 = Avx.Multiply(Avx.Subtract(Avx.ConvertToVector256Double(hi), _maxOrigin), _inv);
        Vector256<double> tn = Avx.Min(t0, t1);
        Vector256<double> tf = Avx.Blend(Avx.Max(t0, t1), Vector256.Create(tMax), 0b1000);
        // Horizontal max of tn (the dead lane is 0: the t ≥ 0 clamp) and min of tf (the dead lane is tMax).
        Vector128<double> n2 = Sse2.Max(tn.GetLower(), tn.GetUpper());
        Vector128<double> f2 = Sse2.Min(tf.GetLower(), tf.GetUpper());
        double near = Sse2.MaxScalar(n2, Sse2.UnpackHigh(n2, n2)).ToScalar();
        double far = Sse2.MinScalar(f2, Sse2.UnpackHigh(f2, f2)).ToScalar();
        tNear = near;
        return near <= far;
    }
}
