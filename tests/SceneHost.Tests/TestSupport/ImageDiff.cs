using System;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>How far two 8-bit RGB images of one size are apart.</summary>
internal readonly record struct ImageDiff(int Pixels, int PixelsOverThreshold, double MeanAbsDiff, int MaxChannelDiff)
{
    public double FractionOverThreshold => (double)PixelsOverThreshold / Pixels;

    /// <summary>Compares channel by channel; a pixel counts as differing when any channel differs by more than <paramref name="threshold"/>.</summary>
    public static ImageDiff Compare(PngImage expected, PngImage actual, int threshold)
    {
        if ((expected.Width, expected.Height) != (actual.Width, actual.Height))
            throw new ArgumentException($"sizes differ: {expected.Width}x{expected.Height} vs {actual.Width}x{actual.Height}");
        int pixels = expected.Width * expected.Height, over = 0, max = 0;
        long sum = 0;
        for (int p = 0; p < pixels; p++)
        {
            int worst = 0;
            for (int c = 0; c < 3; c++)
            {
                int d = Math.Abs(expected.Rgb[3 * p + c] - actual.Rgb[3 * p + c]);
                sum += d;
                worst = Math.Max(worst, d);
            }
            if (worst > threshold) over++;
            max = Math.Max(max, worst);
        }
        return new ImageDiff(pixels, over, (double)sum / (3.0 * pixels), max);
    }

    public override string ToString() =>
        $"{PixelsOverThreshold}/{Pixels} pixels ({FractionOverThreshold:P2}) over threshold, mean |Δ| {MeanAbsDiff:F3}/255, max |Δ| {MaxChannelDiff}/255";
}
