using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// Linear float RGB → 8-bit sRGB: exposure, tone curve, exact sRGB OETF, round to nearest.
/// Pure function of its inputs (no threading, no platform-dependent shortcuts beyond Math.Pow in a fixed table).
/// </summary>
public static class ToneMapper
{
    /// <summary>
    /// Maps interleaved linear RGB (<paramref name="linearRgb"/>.Length a multiple of 3) into <paramref name="srgb8"/> of the same length.
    /// NaN channels become 0, negatives 0, +∞ full white.
    /// </summary>
    /// <returns>The number of pixels that had at least one NaN channel.</returns>
    public static int Map(ReadOnlySpan<float> linearRgb, Span<byte> srgb8, ToneMapSettings settings)
    {
        ArgumentNullException.ThrowIfNull(settings);
        if (linearRgb.Length % 3 != 0)
            throw new ArgumentException($"Linear RGB length {linearRgb.Length} is not a multiple of 3.", nameof(linearRgb));
        if (srgb8.Length != linearRgb.Length)
            throw new ArgumentException($"Output length {srgb8.Length} differs from input length {linearRgb.Length}.", nameof(srgb8));

        double exposure = settings.Exposure;
        ToneCurve curve = settings.Curve;
        int nanPixels = 0;
        for (int i = 0; i < linearRgb.Length; i += 3)
        {
            bool anyNaN = false;
            for (int c = 0; c < 3; c++)
            {
                float v = linearRgb[i + c];
                anyNaN |= float.IsNaN(v);
                srgb8[i + c] = MapChannel(v, exposure, curve);
            }
            if (anyNaN) nanPixels++;
        }
        return nanPixels;
    }

    /// <summary>Allocating convenience form of <see cref="Map(ReadOnlySpan{float}, Span{byte}, ToneMapSettings)"/>.</summary>
    public static byte[] Map(ReadOnlySpan<float> linearRgb, ToneMapSettings settings, out int nanPixels)
    {
        byte[] output = new byte[linearRgb.Length];
        nanPixels = Map(linearRgb, output, settings);
        return output;
    }

    /// <summary>One channel through exposure, curve and 8-bit sRGB encoding.</summary>
    public static byte MapChannel(float linear, double exposure, ToneCurve curve)
    {
        if (float.IsNaN(linear) || linear <= 0) return 0;
        double x = linear * exposure;
        if (double.IsNaN(x)) return 0;                  // ∞ · 0 exposure
        if (double.IsPositiveInfinity(x)) return 255;   // every curve tends to 1, but ∞/∞ would give NaN
        return SrgbTransfer.Quantize(ApplyCurve(x, curve));
    }

    /// <summary>The tone curve alone, for finite x ≥ 0; the result is in [0, 1].</summary>
    public static double ApplyCurve(double x, ToneCurve curve) => curve switch
    {
        ToneCurve.Clamp => Math.Min(x, 1.0),
        ToneCurve.Reinhard => x / (1.0 + x),
        // Beyond 1e6 the fit is above 1 (its limit is 2.51/2.43) and clamps; the guard keeps x² from overflowing to ∞/∞.
        ToneCurve.AcesFitted => x > 1e6 ? 1.0 : Math.Clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0),
        _ => throw new ArgumentOutOfRangeException(nameof(curve), curve, "Unknown tone curve."),
    };
}
