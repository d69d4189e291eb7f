using System;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Devices;

/// <summary>
/// <see cref="DeviceMath"/>'s exp, log, pow, sin, cos, atan, atan2 and acos (what CUDA kernels run in place of libdevice) against <see cref="Math"/>
/// (glibc's, correctly rounded in practice) at 200 000 seeded points per range, as distance in units in the last place.
/// </summary>
public sealed class DeviceMathTests
{
    private const int Points = 200_000;

    /// <summary>Bound 1 ulp: the Taylor truncation (≈ 4·10⁻¹⁸ relative) and Horner rounding leave at most one ulp (measured: 1).</summary>
    [Fact]
    public void ExpIsWithinOneUlpOfMathExp()
    {
        var rng = new Random(13);
        long worst = 0;
        for (int i = 0; i < Points; i++)
        {
            double x = (rng.NextDouble() * 2 - 1) * 708;
            worst = Math.Max(worst, Ulps(DeviceMath.Exp(x), Math.Exp(x)));
        }
        foreach (double x in new[] { 0.0, 1e-300, -1e-300, 0.5 * Math.Log(2), 1, -1, 700, -700, 709.78 })
            worst = Math.Max(worst, Ulps(DeviceMath.Exp(x), Math.Exp(x)));
        Assert.True(worst <= 1, $"exp: {worst} ulp");
    }

    /// <summary>Bound 1 ulp: the head/tail sum of e·ln 2 and the atanh series (measured: 1).</summary>
    [Fact]
    public void LogIsWithinOneUlpOfMathLog()
    {
        var rng = new Random(14);
        long worst = 0;
        for (int i = 0; i < Points; i++)
        {
            double x = Math.Pow(10, (rng.NextDouble() * 2 - 1) * 307);
            worst = Math.Max(worst, Ulps(DeviceMath.Log(x), Math.Log(x)));
            double near1 = 1 + (rng.NextDouble() - 0.5) * 1e-3; // where log is small and relative error shows most
            worst = Math.Max(worst, Ulps(DeviceMath.Log(near1), Math.Log(near1)));
        }
        Assert.True(worst <= 1, $"log: {worst} ulp");
    }

    /// <summary>
    /// Bound 2 ulp over x ∈ [10⁻¹², 10¹²], |y| ≤ 8 (the step controller's err^(−1/(order+1)), the Power law's (1 − u)^b):
    /// exp's ulp plus y times log's residual error through the FMA-split product (measured: 1).
    /// </summary>
    [Fact]
    public void PowIsWithinTwoUlpOfMathPow()
    {
        var rng = new Random(15);
        long worst = 0;
        for (int i = 0; i < Points; i++)
        {
            double x = Math.Pow(10, (rng.NextDouble() * 2 - 1) * 12), y = (rng.NextDouble() * 2 - 1) * 8;
            worst = Math.Max(worst, Ulps(DeviceMath.Pow(x, y), Math.Pow(x, y)));
        }
        Assert.True(worst <= 2, $"pow: {worst} ulp");
    }

    /// <summary>
    /// Bound 1 ulp where |sin|, |cos| ≥ 10⁻³ (the polynomials' truncation is ≈ 10⁻¹⁹; near a zero the reduced argument's
    /// absolute error, ≈ 2⁻¹¹⁹·|x|, is what shows, so there the bound is 10⁻¹⁷ absolute). Angles in [−4π, 4π] (measured: 1 ulp).
    /// </summary>
    [Fact]
    public void SinAndCosAreWithinOneUlpOfMath()
    {
        var rng = new Random(16);
        long worst = 0;
        double worstAbs = 0;
        for (int i = 0; i < Points; i++)
        {
            double x = (rng.NextDouble() * 2 - 1) * 4 * Math.PI;
            foreach ((double mine, double lib) in new[] { (DeviceMath.Sin(x), Math.Sin(x)), (DeviceMath.Cos(x), Math.Cos(x)) })
            {
                if (Math.Abs(lib) >= 1e-3) worst = Math.Max(worst, Ulps(mine, lib));
                else worstAbs = Math.Max(worstAbs, Math.Abs(mine - lib));
            }
        }
        Assert.True(worst <= 1, $"sin/cos: {worst} ulp");
        Assert.True(worstAbs <= 1e-17, $"sin/cos near zeros: {worstAbs:E2} absolute");
    }

    /// <summary>
    /// Bounds: atan 2 ulp (the reduced argument's division and the π/4 or π/2 offset each round once); atan2 3 ulp (the
    /// quotient's rounding and, for x &lt; 0, π − t's on top); acos and asin 3 ulp (atan2 of a rounded square root). Measured: 2, 3, 3, 3.
    /// </summary>
    [Fact]
    public void AtanAtan2AcosAndAsinAreWithinAFewUlpOfMath()
    {
        var rng = new Random(17);
        long atan = 0, atan2 = 0, acos = 0, asin = 0;
        for (int i = 0; i < Points; i++)
        {
            double x = Math.Pow(10, (rng.NextDouble() * 2 - 1) * 6) * (rng.Next(2) == 0 ? -1 : 1);
            double y = (rng.NextDouble() * 2 - 1) * 10, c = rng.NextDouble() * 2 - 1;
            atan = Math.Max(atan, Ulps(DeviceMath.Atan(x), Math.Atan(x)));
            atan2 = Math.Max(atan2, Ulps(DeviceMath.Atan2(y, x), Math.Atan2(y, x)));
            acos = Math.Max(acos, Ulps(DeviceMath.Acos(c), Math.Acos(c)));
            asin = Math.Max(asin, Ulps(DeviceMath.Asin(c), Math.Asin(c)));
        }
        Assert.True(atan <= 2 && atan2 <= 3 && acos <= 3 && asin <= 3, $"atan {atan}, atan2 {atan2}, acos {acos}, asin {asin} ulp");
    }

    [Theory]
    [InlineData(0.0, 1.0)]
    [InlineData(0.0, -1.0)]
    [InlineData(1.0, 0.0)]
    [InlineData(-1.0, 0.0)]
    [InlineData(double.PositiveInfinity, double.NegativeInfinity)]
    [InlineData(2.0, double.PositiveInfinity)]
    [InlineData(2.0, double.NegativeInfinity)]
    public void Atan2SpecialValuesAreMathAtan2s(double y, double x) => Assert.Equal(Math.Atan2(y, x), DeviceMath.Atan2(y, x));

    [Theory]
    [InlineData(0.0, 2.0)]
    [InlineData(0.0, -0.2)]
    [InlineData(-2.0, 3.0)]
    [InlineData(-2.0, 2.0)]
    [InlineData(-2.0, 0.5)]
    [InlineData(1.0, double.NaN)]
    [InlineData(double.NaN, 0.0)]
    [InlineData(double.PositiveInfinity, -1.0)]
    [InlineData(double.PositiveInfinity, 2.0)]
    [InlineData(0.5, double.PositiveInfinity)]
    [InlineData(2.0, double.NegativeInfinity)]
    [InlineData(1e-300, -4.0)]
    public void PowSpecialValuesAreMathPows(double x, double y) => Assert.Equal(Math.Pow(x, y), DeviceMath.Pow(x, y));

    [Theory]
    [InlineData(0.0)]
    [InlineData(-1.0)]
    [InlineData(double.NaN)]
    [InlineData(double.PositiveInfinity)]
    [InlineData(4.9e-324)]
    public void LogSpecialValuesAreMathLogs(double x) => Assert.Equal(Math.Log(x), DeviceMath.Log(x));

    [Theory]
    [InlineData(double.NaN)]
    [InlineData(double.NegativeInfinity)]
    [InlineData(double.PositiveInfinity)]
    [InlineData(-800.0)]
    [InlineData(710.0)]
    public void ExpSpecialValuesAreMathExps(double x) => Assert.Equal(Math.Exp(x), DeviceMath.Exp(x));

    private static long Ulps(double a, double b)
    {
        if (a == b) return 0;
        if (double.IsNaN(a) || double.IsNaN(b) || Math.Sign(a) != Math.Sign(b)) return long.MaxValue;
        return Math.Abs(BitConverter.DoubleToInt64Bits(a) - BitConverter.DoubleToInt64Bits(b));
    }
}
