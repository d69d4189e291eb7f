using System;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Common;

/// <summary>
/// The kernel-safe math forms against the library calls they replace on the CPU path, bit for bit: the physics switched to
/// them, so any difference would change every CPU render.
/// </summary>
public sealed class ScalarMathTests
{
    private static double[] Values()
    {
        var rng = new Random(20261222);
        var list = new System.Collections.Generic.List<double>
        {
            0.0, -0.0, 1e-310, -1e-310, Math.PI, -Math.PI / 2, 1e22, -1e300, double.Epsilon,
            double.NaN, double.PositiveInfinity, double.NegativeInfinity, 0.5, 1, -1,
        };
        for (int i = 0; i < 20000; i++) list.Add((rng.NextDouble() - 0.5) * Math.Pow(10, rng.Next(-12, 12)));
        return list.ToArray();
    }

    private static long Bits(double x) => BitConverter.DoubleToInt64Bits(x);

    [Fact]
    public void SinCosEqualsMathSinCos()
    {
        foreach (double x in Values())
        {
            (double s, double c) = Math.SinCos(x);
            ScalarMath.SinCos(x, out double s2, out double c2);
            Assert.True(Bits(s) == Bits(s2) && Bits(c) == Bits(c2), $"SinCos({x:R}) differs");
        }
    }

    [Fact]
    public void ClampEqualsMathClampIncludingSignedZeroAndNaN()
    {
        double[] v = Values();
        for (int i = 0; i + 2 < v.Length; i += 3)
        {
            double lo = Math.Min(v[i + 1], v[i + 2]), hi = Math.Max(v[i + 1], v[i + 2]);
            if (double.IsNaN(lo) || double.IsNaN(hi)) continue; // Math.Clamp's bounds must be ordered numbers
            Assert.Equal(Bits(Math.Clamp(v[i], lo, hi)), Bits(ScalarMath.Clamp(v[i], lo, hi)));
        }
        Assert.Equal(Bits(-0.0), Bits(ScalarMath.Clamp(-0.0, 0, 1))); // Math.Clamp keeps −0; Max(−0, 0) would not
        Assert.True(double.IsNaN(ScalarMath.Clamp(double.NaN, 0, 1)));
    }

    [Fact]
    public void SignEqualsMathSignAndIsZeroForNaN()
    {
        foreach (double x in Values())
        {
            if (double.IsNaN(x)) Assert.Equal(0, ScalarMath.Sign(x));
            else Assert.Equal(Math.Sign(x), ScalarMath.Sign(x));
        }
    }
}
