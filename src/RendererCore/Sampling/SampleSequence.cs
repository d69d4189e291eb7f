using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Sampling;

namespace XPrimeRay.RendererCore.Sampling;

/// <summary>
/// Low-discrepancy sub-pixel and lens samples: Kronecker sequences of Roberts (2018, "The unreasonable effectiveness of
/// quasirandom sequences") — R₂ (α = φ₂⁻¹, φ₂⁻², φ₂ the plastic number, the real root of x³ = x + 1) for the film offsets,
/// and the last two axes of R₄ (α = φ₄⁻³, φ₄⁻⁴, φ₄ the real root of x⁵ = x + 1) for the lens, so the two pairs are not
/// locked to each other — each shifted per pixel by a Cranley–Patterson rotation hashed from (pixel, seed). Sample s of a pixel depends only on (pixel, s, seed), never on
/// threads, bands or how samples are split across calls; the first N samples of a pixel fill [0, 1)⁴ with discrepancy
/// O(log⁴N / N) instead of random sampling's O(N^-½).
/// </summary>
public static class SampleSequence
{
    private const double Phi2 = 1.3247179572447460, Phi4 = 1.1673039782614187;
    private const double A1 = 1 / Phi2, A2 = A1 / Phi2, A3 = 1 / (Phi4 * Phi4 * Phi4), A4 = A3 / Phi4;

    /// <summary>Sample <paramref name="s"/> of pixel (x, y): film offsets (u, v) and lens coordinates (lu, lv), each in [0, 1).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static (double U, double V, double LensU, double LensV) Sample(int x, int y, int s, ulong seed)
    {
        ulong state = Hashing.PixelSeed(x, y, -1, seed);
        double r1 = Hashing.NextUnit(ref state), r2 = Hashing.NextUnit(ref state);
        double r3 = Hashing.NextUnit(ref state), r4 = Hashing.NextUnit(ref state);
        return (Frac(r1 + s * A1), Frac(r2 + s * A2), Frac(r3 + s * A3), Frac(r4 + s * A4));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static double Frac(double x) => x - System.Math.Floor(x);
}
