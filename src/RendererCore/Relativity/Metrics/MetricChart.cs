using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>Which coordinates x^μ = (x⁰, x¹, x², x³) a metric uses, and so how it maps to the scene's ℝ³.</summary>
public enum MetricChart : byte
{
    /// <summary>(t, x, y, z); scene position = (x, y, z) (Minkowski, Kerr–Schild, user metrics).</summary>
    Cartesian = 0,
    /// <summary>(t, r, θ, φ); scene position = r(sinθ cosφ, sinθ sinφ, cosθ) (Schwarzschild, Boyer–Lindquist).</summary>
    Spherical = 1,
    /// <summary>
    /// (t, ℓ, θ, φ) with proper radial length ℓ through a wormhole throat at ℓ = 0; side = sign ℓ picks one
    /// of two ℝ³ copies, and scene position = r(ℓ)(sinθ cosφ, sinθ sinφ, cosθ) within that copy.
    /// </summary>
    WormholeSpherical = 2,
}
