using System;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class ToneMapperTests
{
    private static byte Encode8(double toneMapped) => (byte)Math.Floor(255 * SrgbTransfer.Oetf(toneMapped) + 0.5);

    [Fact]
    public void ClampCurveIsPlainSrgbEncoding()
    {
        float[] linear = { 0f, 0.0031308f, 0.5f, 1f, 2f, 0.18f };
        byte[] srgb = ToneMapper.Map(linear, ToneMapSettings.Default, out int nan);
        // 0.5 → 255·0.73536 = 187.52 → 188; 0.18 (mid grey) → 255·0.46135 = 117.6 → 118; 0.0031308 → 10.31 → 10.
        Assert.Equal(new byte[] { 0, 10, 188, 255, 255, 118 }, srgb);
        Assert.Equal(0, nan);
    }

    [Theory]
    [InlineData(1.0, 0.5)]            // 1 / (1 + 1)
    [InlineData(3.0, 0.75)]           // 3 / 4
    [InlineData(0.25, 0.2)]           // 0.25 / 1.25
    public void ReinhardMatchesClosedForm(double x, double expected)
    {
        Assert.Equal(expected, ToneMapper.ApplyCurve(x, ToneCurve.Reinhard), 1e-15);
        Assert.Equal(Encode8(expected), ToneMapper.MapChannel((float)x, 1.0, ToneCurve.Reinhard));
    }

    [Theory]
    [InlineData(1.0, 2.54 / 3.16)]                                          // (2.51 + 0.03) / (2.43 + 0.59 + 0.14)
    [InlineData(0.5, 0.5 * (1.255 + 0.03) / (0.5 * (1.215 + 0.59) + 0.14))]
    [InlineData(0.0, 0.0)]
    [InlineData(100.0, 1.0)]                                                // beyond x ≈ 7.24 the fit exceeds 1 and clamps
    public void AcesFitMatchesNarkowiczFormula(double x, double expected)
    {
        // 1e-15: one rational expression in doubles; the oracle is written with different operand grouping.
        Assert.Equal(expected, ToneMapper.ApplyCurve(x, ToneCurve.AcesFitted), 1e-15);
    }

    [Fact]
    public void AcesFitStaysFiniteForHugeInputs()
    {
        Assert.Equal(1.0, ToneMapper.ApplyCurve(1e200, ToneCurve.AcesFitted));
        Assert.Equal(255, ToneMapper.MapChannel(float.MaxValue, 1.0, ToneCurve.AcesFitted));
    }

    [Fact]
    public void ExposureIsAMultiplierBeforeTheCurve()
    {
        foreach (ToneCurve curve in Enum.GetValues<ToneCurve>())
            for (float v = 0.01f; v < 4; v *= 1.37f)
                // Doubling exposure on v must equal unit exposure on 2v: v·2 and (2v)·1 are the same double exactly.
                Assert.Equal(ToneMapper.MapChannel(2 * v, 1.0, curve), ToneMapper.MapChannel(v, 2.0, curve));
    }

    [Fact]
    public void NaNBecomesZeroAndIsCountedPerPixel()
    {
        float[] linear =
        {
            float.NaN, 0.5f, 0.5f,        // one NaN channel
            float.NaN, float.NaN, 1f,     // two NaN channels, still one pixel
            0.5f, 0.5f, 0.5f,
        };
        byte[] srgb = ToneMapper.Map(linear, new ToneMapSettings(1.0, ToneCurve.Reinhard), out int nanPixels);

        Assert.Equal(2, nanPixels);
        Assert.Equal(0, srgb[0]);
        Assert.Equal(0, srgb[3]);
        Assert.Equal(0, srgb[4]);
        Assert.Equal(Encode8(0.5 / 1.5), srgb[1]);
        Assert.Equal(Encode8(0.5), srgb[5]); // Reinhard(1) = 0.5
    }

    [Fact]
    public void NegativeAndInfiniteValuesAreClampedNotCountedAsNaN()
    {
        float[] linear = { -1f, float.NegativeInfinity, float.PositiveInfinity };
        foreach (ToneCurve curve in Enum.GetValues<ToneCurve>())
        {
            byte[] srgb = ToneMapper.Map(linear, new ToneMapSettings(1.0, curve), out int nan);
            Assert.Equal(new byte[] { 0, 0, 255 }, srgb);
            Assert.Equal(0, nan);
        }
    }

    [Fact]
    public void ZeroExposureTimesInfinityIsBlack()
    {
        Assert.Equal(0, ToneMapper.MapChannel(float.PositiveInfinity, 0.0, ToneCurve.Clamp));
    }

    [Fact]
    public void SettingsRejectBadExposure()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new ToneMapSettings(-1));
        Assert.Throws<ArgumentOutOfRangeException>(() => new ToneMapSettings(double.NaN));
        Assert.Throws<ArgumentOutOfRangeException>(() => ToneMapSettings.Default with { Exposure = double.PositiveInfinity });
    }

    [Fact]
    public void LengthMismatchIsRejected()
    {
        Assert.Throws<ArgumentException>(() => ToneMapper.Map(new float[4], new byte[4], ToneMapSettings.Default));
        Assert.Throws<ArgumentException>(() => ToneMapper.Map(new float[3], new byte[6], ToneMapSettings.Default));
    }
}
