using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>Exact state equality, for deciding whether cached stages may be reused.</summary>
internal static class StateComparison
{
    /// <summary>
    /// True when a and b are equal bit for bit (<see cref="IStateVector{TSelf}.SameBits"/>): identical bits are identical
    /// doubles; the only equal values with different bits, ±0, just cost a recomputation.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static bool AreEqual<TState>(in TState a, in TState b) where TState : struct, IStateVector<TState> => a.SameBits(in b);

    /// <summary>
    /// Byte-wise equality of two states, for <see cref="IStateVector{TSelf}.SameBits"/> implementations. States without
    /// references are compared as bytes; others go through the <see cref="IStateVector{TSelf}"/> operations: for finite
    /// doubles a − b is exactly zero iff a = b, and with absTol = 1, relTol = 0 the error norm is the max-norm of that
    /// difference (NaN: false). Spans: CPU only (GPU states compare their doubles one by one).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static bool SameBytes<TState>(in TState a, in TState b) where TState : struct, IStateVector<TState>
    {
        if (!RuntimeHelpers.IsReferenceOrContainsReferences<TState>())
            return MemoryMarshal.AsBytes(new ReadOnlySpan<TState>(in a)).SequenceEqual(MemoryMarshal.AsBytes(new ReadOnlySpan<TState>(in b)));
        TState difference = a.AddScaled(in b, -1.0);
        return a.ErrorNorm(in difference, in b, 1.0, 0.0) == 0.0;
    }
}
