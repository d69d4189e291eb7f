using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// The scalar form of <see cref="SlabTest"/> (its set-up and its test, in plain double arithmetic with no intrinsics and no
/// unsafe reads): the CPU's fallback where AVX is missing and the slab test GPU kernels run. <see cref="SlabTest"/>'s AVX path
/// computes the same numbers.
/// </summary>
internal readonly struct SlabPlanes
{
    /// <summary>1 / direction per axis (a zero or NaN component replaced by 10⁻³⁰⁰, which keeps the products NaN-free).</summary>
    public readonly double Ix, Iy, Iz;
    /// <summary>Origins of the near planes (o + pad for a positive direction, o − pad otherwise) and of the far planes.</summary>
    public readonly double Nx, Ny, Nz, Fx, Fy, Fz;
    /// <summary>Whether the direction is positive per axis (then the near plane is the box minimum).</summary>
    public readonly bool PosX, PosY, PosZ;
    /// <summary>The pad every box is grown by (<see cref="SlabTest.RelativePad"/> of the segment's and the mesh's scale).</summary>
    public readonly double Pad;

    public SlabPlanes(Double3 a, Double3 b, double sceneScale)
    {
        Double3 d = b - a;
        Pad = SlabTest.RelativePad * Math.Max(sceneScale, Math.Max(a.MaxAbsComponent(), b.MaxAbsComponent()));
        Axis(a.X, d.X, Pad, out Ix, out Nx, out Fx, out PosX);
        Axis(a.Y, d.Y, Pad, out Iy, out Ny, out Fy, out PosY);
        Axis(a.Z, d.Z, Pad, out Iz, out Nz, out Fz, out PosZ);
    }

    private static void Axis(double o, double d, double pad, out double inv, out double near, out double far, out bool positive)
    {
        if (d == 0 || double.IsNaN(d)) d = 1e-300;
        inv = 1.0 / d;
        positive = inv > 0;
        // Near plane min − pad: (min − pad − o)·inv = (min − (o + pad))·inv; mirror for a negative direction.
        near = positive ? o + pad : o - pad;
        far = positive ? o - pad : o + pad;
    }

    /// <summary>Whether the padded box of <paramref name="node"/> meets the segment within [0, <paramref name="tMax"/>]; entry parameter out.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public bool Hit(in BlasNode node, double tMax, out double tNear)
    {
        double tnx = ((PosX ? node.MinX : node.MaxX) - Nx) * Ix;
        double tfx = ((PosX ? node.MaxX : node.MinX) - Fx) * Ix;
        double tny = ((PosY ? node.MinY : node.MaxY) - Ny) * Iy;
        double tfy = ((PosY ? node.MaxY : node.MinY) - Fy) * Iy;
        double tnz = ((PosZ ? node.MinZ : node.MaxZ) - Nz) * Iz;
        double tfz = ((PosZ ? node.MaxZ : node.MinZ) - Fz) * Iz;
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
