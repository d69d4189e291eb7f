using System;
using XPrimeRay.RendererCore.Sampling;

namespace XPrimeRay.RendererCore.Sampling;

/// <summary>
/// Per-pixel adaptive sampling (scene key <c>camera.adaptive</c>): after <see cref="MinSamples"/> samples a pixel stops
/// once the standard error of its mean luminance, √(s²/n) with s² the unbiased sample variance, is at most
/// max(<see cref="NoiseTarget"/> × |mean|, <see cref="AbsoluteFloor"/>); <see cref="Scene.CameraDesc.SamplesPerPixel"/>
/// caps it. The test reads only the pixel's own samples, which depend only on (pixel, sample index, seed), so the
/// image does not depend on threads or on how samples are split across calls.
/// </summary>
public sealed record AdaptiveSampling(int MinSamples, double NoiseTarget)
{
    /// <summary>
    /// Linear-radiance floor of the stopping test: dark pixels (mean below NoiseTarget⁻¹ × 1e-3) stop at an absolute
    /// standard error of 1e-3, a thousandth of a white of 1, below one 8-bit step after any tone curve.
    /// </summary>
    public const double AbsoluteFloor = 1e-3;

    /// <summary>Every pixel takes the full sample count.</summary>
    public static AdaptiveSampling Off { get; } = new(0, 0);

    public bool Enabled => MinSamples > 0;

    /// <summary>Whether a pixel with <paramref name="n"/> samples of luminance sum <paramref name="sum"/> and square sum <paramref name="squares"/> has met the target.</summary>
    public bool Converged(int n, double sum, double squares)
    {
        if (!Enabled || n < MinSamples || n < 2) return false;
        double mean = sum / n;
        double variance = Math.Max(0, (squares - sum * mean) / (n - 1));
        return Math.Sqrt(variance / n) <= Math.Max(NoiseTarget * Math.Abs(mean), AbsoluteFloor);
    }
}
