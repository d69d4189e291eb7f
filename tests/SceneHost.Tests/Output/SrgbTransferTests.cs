using System;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class SrgbTransferTests
{
    [Theory]
    // Closed forms of IEC 61966-2-1: 12.92·v below 0.0031308, 1.055·v^(1/2.4) − 0.055 above; values from double arithmetic.
    [InlineData(0.0, 0.0)]
    [InlineData(0.0031308, 0.040449936)]            // 12.92 · 0.0031308, the end of the linear toe
    [InlineData(0.5, 0.7353569830524495)]           // 1.055 · 0.5^(1/2.4) − 0.055
    [InlineData(1.0, 1.0)]
    public void OetfAtKnownPoints(double linear, double expected)
    {
        // 1e-15: a couple of ulps of values ≤ 1, room for pow's last-bit rounding and nothing more.
        Assert.Equal(expected, SrgbTransfer.Oetf(linear), 1e-15);
    }

    [Fact]
    public void OetfIsContinuousAcrossTheBreakWithinTheStandardsRounding()
    {
        // The standard's constants are rounded, so the two pieces differ at the break by ~4e-8 — no more.
        double below = 12.92 * SrgbTransfer.LinearThreshold;
        double above = 1.055 * Math.Pow(SrgbTransfer.LinearThreshold, 1 / 2.4) - 0.055;
        Assert.True(Math.Abs(above - below) < 1e-7);
        Assert.Equal(below, SrgbTransfer.Oetf(SrgbTransfer.LinearThreshold));
    }

    [Fact]
    public void OutOfRangeAndNaNAreClamped()
    {
        Assert.Equal(0.0, SrgbTransfer.Oetf(double.NaN));
        Assert.Equal(0.0, SrgbTransfer.Oetf(-3));
        Assert.Equal(1.0, SrgbTransfer.Oetf(7));
        Assert.Equal(0, SrgbTransfer.Quantize(double.NaN));
        Assert.Equal(255, SrgbTransfer.Quantize(double.PositiveInfinity));
    }

    [Fact]
    public void EotfInvertsOetf()
    {
        for (double v = 0; v <= 1; v += 1.0 / 997)
            // 1e-12: each piece is smooth and well conditioned, so only pow's rounding remains. The pieces' break points
            // (0.0031308 encode side, 0.04045/12.92 decode side) differ by ~1e-9 and no sample falls in that sliver.
            Assert.Equal(v, SrgbTransfer.Eotf(SrgbTransfer.Oetf(v)), 1e-12);
    }

    [Fact]
    public void QuantizeEqualsRoundedOetfOnDenseSweep()
    {
        // Oracle: round-half-up of 255·OETF(v) computed directly. The threshold search may disagree only for
        // inputs within a few ulps of a step, where 255·OETF(v) is within 1e-9 of a half-integer.
        int checkedCount = 0;
        for (int i = 0; i <= 200_000; i++)
        {
            double v = Math.Pow(i / 200_000.0, 3); // dense near black, where the linear toe and first codes live
            double scaled = 255 * SrgbTransfer.Oetf(v);
            if (Math.Abs(scaled - Math.Floor(scaled) - 0.5) < 1e-9) continue;
            Assert.Equal((byte)Math.Floor(scaled + 0.5), SrgbTransfer.Quantize(v));
            checkedCount++;
        }
        Assert.True(checkedCount > 199_000);
    }

    [Fact]
    public void QuantizeHitsEveryCodeValue()
    {
        // Encoding the exact decode of each code value must give that code back: no code is skipped or doubled.
        for (int k = 0; k <= 255; k++)
            Assert.Equal(k, SrgbTransfer.Quantize(SrgbTransfer.Eotf(k / 255.0)));
    }
}
