using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>
/// Differences between two films of the same size (linear radiance). Psnr is in dB with peak 1 over radiance
/// clamped to [0, 1] (+∞ for identical films); StageTimeRatio is A's stage time over B's.
/// </summary>
public sealed record CompareMetrics(
    double Rmse,
    double Psnr,
    double MaxAbsDifference,
    int HitMaskMismatches,
    int Pixels,
    IReadOnlyDictionary<string, double> StageTimeRatio)
{
    /// <summary>Metrics of <paramref name="a"/> against <paramref name="b"/>; stage ratios are a/b.</summary>
    public static CompareMetrics Of(FilmBuffer a, FilmBuffer b, Telemetry.RenderStats? statsA = null, Telemetry.RenderStats? statsB = null)
    {
        RequireSameSize(a, b);
        double sumSq = 0, sumSqClamped = 0, maxAbs = 0;
        for (int i = 0; i < a.Radiance.Length; i++)
        {
            double d = a.Radiance[i] - (double)b.Radiance[i];
            sumSq += d * d;
            double dc = Math.Clamp(a.Radiance[i], 0, 1) - Math.Clamp(b.Radiance[i], 0, 1);
            sumSqClamped += dc * dc;
            maxAbs = Math.Max(maxAbs, Math.Abs(d));
        }
        int mismatches = 0;
        for (int p = 0; p < a.Termination.Length; p++)
            if ((a.Termination[p] == (byte)TerminationCode.Hit) != (b.Termination[p] == (byte)TerminationCode.Hit)) mismatches++;
        int n = a.Radiance.Length;
        double mseClamped = sumSqClamped / n;
        var ratios = new Dictionary<string, double>(StringComparer.Ordinal);
        if (statsA is not null && statsB is not null)
        {
            var bStages = new Dictionary<string, double>(StringComparer.Ordinal);
            foreach (var (k, v) in statsB.StageMilliseconds) bStages[k] = v;
            foreach (var (k, v) in statsA.StageMilliseconds)
                if (bStages.TryGetValue(k, out double vb) && vb > 0) ratios[k] = v / vb;
        }
        return new CompareMetrics(Math.Sqrt(sumSq / n), mseClamped == 0 ? double.PositiveInfinity : 10 * Math.Log10(1 / mseClamped),
            maxAbs, mismatches, a.Width * a.Height, ratios);
    }

    /// <summary>
    /// A viewable difference image (linear RGB): per-pixel |a − b| summed over channels, scaled so the largest
    /// difference is 1, shown as a heat ramp (black → red → yellow → white); hit-mask mismatches are magenta.
    /// </summary>
    public static float[] DifferenceImage(FilmBuffer a, FilmBuffer b)
    {
        RequireSameSize(a, b);
        int pixels = a.Width * a.Height;
        double[] diff = new double[pixels];
        double max = 0;
        for (int p = 0; p < pixels; p++)
        {
            double d = 0;
            for (int c = 0; c < 3; c++) d += Math.Abs(a.Radiance[p * 3 + c] - (double)b.Radiance[p * 3 + c]);
            diff[p] = d;
            max = Math.Max(max, d);
        }
        float[] rgb = new float[pixels * 3];
        for (int p = 0; p < pixels; p++)
        {
            bool mask = (a.Termination[p] == (byte)TerminationCode.Hit) != (b.Termination[p] == (byte)TerminationCode.Hit);
            double t = max > 0 ? diff[p] / max : 0;
            rgb[p * 3] = mask ? 1 : (float)Math.Clamp(3 * t, 0, 1);
            rgb[p * 3 + 1] = mask ? 0 : (float)Math.Clamp(3 * t - 1, 0, 1);
            rgb[p * 3 + 2] = mask ? 1 : (float)Math.Clamp(3 * t - 2, 0, 1);
        }
        return rgb;
    }

    private static void RequireSameSize(FilmBuffer a, FilmBuffer b)
    {
        if (a.Width != b.Width || a.Height != b.Height)
            throw new ArgumentException($"films differ in size ({a.Width}x{a.Height} vs {b.Width}x{b.Height}); compare renders of one resolution.");
    }
}
