using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// <see cref="RayState4.SameBits"/> (the FSAL reuse test, written without spans for GPU kernels) against the byte comparison it
/// replaced: equal exactly when all 80 bytes are.
/// </summary>
public sealed class RayState4SameBitsTests
{
    [Fact]
    public void AgreesWithAByteComparisonOnEveryComponent()
    {
        var baseState = new RayState4(new Vector4d(1, 2, 3, 4), new Vector4d(-1, 0.5, 0.25, 0), 7, 1e-9);
        Assert.True(baseState.SameBits(baseState));
        for (int component = 0; component < 10; component++)
        foreach (double value in new[] { -0.0, double.NaN, BitConverter.Int64BitsToDouble(1), 2.0000000000000004 })
        {
            RayState4 other = baseState;
            Set(ref other, component, value);
            bool bytesEqual = Bytes(baseState).AsSpan().SequenceEqual(Bytes(other));
            Assert.Equal(bytesEqual, baseState.SameBits(other));
            Assert.True(other.SameBits(other)); // a NaN equals itself bit for bit
        }
    }

    private static void Set(ref RayState4 s, int i, double v)
    {
        if (i < 4) s.X[i] = v;
        else if (i < 8) s.K[i - 4] = v;
        else if (i == 8) s.Lambda = v;
        else s.ConstraintDrift = v;
    }

    private static byte[] Bytes(RayState4 s) =>
        System.Runtime.InteropServices.MemoryMarshal.AsBytes(new ReadOnlySpan<RayState4>(in s)).ToArray();
}
