using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Tensors;

/// <summary>
/// Packing of a symmetric index pair (μ, ν) into 0..9, row-major over the upper triangle:
/// 00 01 02 03 11 12 13 22 23 33.
/// </summary>
public static class SymmetricIndex
{
    /// <summary>Packed slot of (μ, ν) = (ν, μ): row i = min(μ, ν) starts at 4i − i(i − 1)/2, minus its i skipped lower entries.</summary>
    /// <remarks>Arithmetic rather than a lookup table, so GPU kernels (which have no static data segment) can index it too.</remarks>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static int Of(int mu, int nu)
    {
        int i = mu < nu ? mu : nu, j = mu < nu ? nu : mu;
        return 4 * i - ((i * (i + 1)) >> 1) + j;
    }
}

/// <summary>Ten packed doubles (a symmetric 4×4).</summary>
/// <remarks>
/// A fixed buffer rather than an inline array: its size is in the metadata, which GPU kernel compilers (ILGPU) read to
/// lay the struct out; an inline array's length exists only for the .NET runtime. Same memory layout, same arithmetic.
/// </remarks>
public unsafe struct Packed10
{
    private fixed double _e[10];

    public double this[int i]
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] readonly get => _e[i];
        [MethodImpl(MethodImplOptions.AggressiveInlining)] set => _e[i] = value;
    }
}

/// <summary>Forty doubles: four packed symmetric 4×4 blocks (a fixed buffer, as <see cref="Packed10"/>).</summary>
public unsafe struct Packed40
{
    private fixed double _e[40];

    public double this[int i]
    {
        [MethodImpl(MethodImplOptions.AggressiveInlining)] readonly get => _e[i];
        [MethodImpl(MethodImplOptions.AggressiveInlining)] set => _e[i] = value;
    }
}
