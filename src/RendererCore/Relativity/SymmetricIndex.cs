using System;
using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Relativity;

/// <summary>
/// Packing of a symmetric index pair (μ, ν) into 0..9, row-major over the upper triangle:
/// 00 01 02 03 11 12 13 22 23 33.
/// </summary>
public static class SymmetricIndex
{
    private static ReadOnlySpan<byte> Map => [0, 1, 2, 3, 1, 4, 5, 6, 2, 5, 7, 8, 3, 6, 8, 9];

    /// <summary>Packed slot of (μ, ν) = (ν, μ).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static int Of(int mu, int nu) => Map[mu * 4 + nu];
}

/// <summary>Ten packed doubles (a symmetric 4×4).</summary>
[InlineArray(10)]
public struct Packed10
{
    private double _e0;
}

/// <summary>Forty doubles: four packed symmetric 4×4 blocks.</summary>
[InlineArray(40)]
public struct Packed40
{
    private double _e0;
}
