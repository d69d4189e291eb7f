using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// The sRGB transfer functions of IEC 61966-2-1 (piecewise: linear toe, then 1/2.4 power) and an exact
/// 8-bit quantiser built from them.
/// </summary>
public static class SrgbTransfer
{
    /// <summary>Linear-segment threshold on the linear side of the encoding (OETF).</summary>
    public const double LinearThreshold = 0.0031308;

    /// <summary>Linear-segment threshold on the encoded side of the decoding (EOTF), as the standard states it.</summary>
    public const double EncodedThreshold = 0.04045;

    // Linear values at which round(255 * Oetf(v)) steps from k to k+1, i.e. the preimages of (k + 0.5) / 255.
    // Quantising by search over these is exactly round-to-nearest of the OETF, monotone by construction,
    // and avoids a pow per channel.
    private static readonly double[] StepThresholds = BuildStepThresholds();

    /// <summary>Encodes linear light in [0, 1] to sRGB-encoded [0, 1]; values outside are clamped first.</summary>
    public static double Oetf(double linear)
    {
        if (!(linear > 0)) return 0; // also maps NaN to 0
        if (linear >= 1) return 1;
        return linear <= LinearThreshold ? 12.92 * linear : 1.055 * Math.Pow(linear, 1.0 / 2.4) - 0.055;
    }

    /// <summary>Decodes sRGB-encoded [0, 1] to linear light; values outside are clamped first.</summary>
    public static double Eotf(double encoded)
    {
        if (!(encoded > 0)) return 0;
        if (encoded >= 1) return 1;
        return encoded <= EncodedThreshold ? encoded / 12.92 : Math.Pow((encoded + 0.055) / 1.055, 2.4);
    }

    /// <summary>round(255 · <see cref="Oetf"/>(linear)) with halves rounded up; NaN and negatives give 0.</summary>
    public static byte Quantize(double linear)
    {
        if (!(linear > 0)) return 0;
        double[] t = StepThresholds;
        // Smallest k with linear < t[k]; the code value is k (t has 255 ascending entries).
        int lo = 0, hi = t.Length;
        while (lo < hi)
        {
            int mid = (lo + hi) >> 1;
            if (linear < t[mid]) hi = mid; else lo = mid + 1;
        }
        return (byte)lo;
    }

    private static double[] BuildStepThresholds()
    {
        double[] t = new double[255];
        for (int k = 0; k < 255; k++)
            t[k] = InverseOetf((k + 0.5) / 255.0);
        return t;
    }

    // Exact inverse of Oetf (its own break point 12.92 * 0.0031308, not the standard's rounded 0.04045,
    // so the thresholds invert the encoder that is actually specified).
    private static double InverseOetf(double encoded) =>
        encoded <= 12.92 * LinearThreshold ? encoded / 12.92 : Math.Pow((encoded + 0.055) / 1.055, 2.4);
}
