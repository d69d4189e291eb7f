using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Per-segment set-up of a conservative slab test against the float boxes of <see cref="BlasNode"/>, in double.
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

    private readonly double _ix, _iy, _iz;
    private readonly double _nx, _ny, _nz; // origins for the near planes
    private readonly double _fx, _fy, _fz; // origins for the far planes
    private readonly int _nearX, _nearY, _nearZ; // float offset of the near plane in a node (0..2 min, 4..6 max)

    public SlabTest(Double3 a, Double3 b, double sceneScale)
    {
        Double3 d = b - a;
        double pad = RelativePad * Math.Max(sceneScale, Math.Max(a.MaxAbsComponent(), b.MaxAbsComponent()));
        Axis(a.X, d.X, pad, out _ix, out _nx, out _fx, out _nearX, 0);
        Axis(a.Y, d.Y, pad, out _iy, out _ny, out _fy, out _nearY, 1);
        Axis(a.Z, d.Z, pad, out _iz, out _nz, out _fz, out _nearZ, 2);
    }

    private static void Axis(double o, double d, double pad, out double inv, out double near, out double far, out int nearOffset, int axis)
    {
        if (d == 0 || double.IsNaN(d)) d = 1e-300;
        inv = 1.0 / d;
        bool positive = inv > 0;
        // Near plane min − pad: (min − pad − o)·inv = (min − (o + pad))·inv; mirror for a negative direction.
        near = positive ? o + pad : o - pad;
        far = positive ? o - pad : o + pad;
        nearOffset = positive ? axis : axis + 4;
    }

    /// <summary>Whether the padded box meets the segment within [0, <paramref name="tMax"/>]; entry parameter out.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public bool Hit(ref BlasNode node, double tMax, out double tNear)
    {
        ref float f = ref Unsafe.As<BlasNode, float>(ref node);
        double tnx = (Unsafe.Add(ref f, _nearX) - _nx) * _ix;
        double tfx = (Unsafe.Add(ref f, _nearX ^ 4) - _fx) * _ix;
        double tny = (Unsafe.Add(ref f, _nearY) - _ny) * _iy;
        double tfy = (Unsafe.Add(ref f, _nearY ^ 4) - _fy) * _iy;
        double tnz = (Unsafe.Add(ref f, _nearZ) - _nz) * _iz;
        double tfz = (Unsafe.Add(ref f, _nearZ ^ 4) - _fz) * _iz;
        double tn = tnx > tny ? tnx : tny;
        tn = tn > tnz ? tn : tnz;
        tn = tn > 0 ? tn : 0;
        double tf = tfx < tfy ? tfx : tfy;
        tf = tf < tfz ? tf : tfz;
        tf = tf < tMax ? tf : tMax;
        tNear = tn;
        return tn <= tf;
    }
}
