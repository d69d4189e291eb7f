using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// Stateless hashing for deterministic randomness: a pixel's sample stream depends only on
/// (pixel, sample index, seed), never on thread or tile order.
/// </summary>
public static class Hashing
{
    /// <summary>SplitMix64 finaliser: a bijective 64-bit mix.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ulong Mix(ulong z)
    {
        z += 0x9E3779B97F4A7C15UL;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
        return z ^ (z >> 31);
    }

    /// <summary>Seed of a pixel's sample stream.</summary>
    public static ulong PixelSeed(int x, int y, int sample, ulong seed) =>
        Mix(Mix(Mix(seed) ^ (uint)x) ^ ((ulong)(uint)y << 32) ^ (ulong)(uint)sample * 0x632BE59BD9B4E019UL);

    /// <summary>Next uniform double in [0, 1) from a SplitMix64 stream.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double NextUnit(ref ulong state)
    {
        state += 0x9E3779B97F4A7C15UL;
        ulong z = state;
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9UL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBUL;
        z ^= z >> 31;
        return (z >> 11) * (1.0 / 9007199254740992.0);
    }
}
