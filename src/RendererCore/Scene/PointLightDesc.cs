using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// An isotropic point light: a surface at distance r from it, its normal at angle θ to the light, receives
/// Color·Intensity·cos θ·w(r) / r^Decay, where w(r) = (1 − (r/Range)⁴)² fades the light out smoothly at Range
/// (w = 1 when Range is infinite). The defaults are the physical inverse-square law; Range and Decay reproduce
/// Godot 4's OmniLight3D attenuation (docs/SCENE_FORMAT.md "Lights").
/// </summary>
public sealed record PointLightDesc
{
    /// <summary>Where the light sits (world units).</summary>
    public Double3 Position { get; init; }
    public Double3 Color { get; init; } = new(1, 1, 1);
    /// <summary>Radiant intensity: the irradiance at unit distance, head-on.</summary>
    public double Intensity { get; init; } = 1;
    /// <summary>Distance (world units) beyond which the light reaches nothing; infinite by default.</summary>
    public double Range { get; init; } = double.PositiveInfinity;
    /// <summary>Exponent of the distance falloff: 2 is the inverse-square law, 0 a constant up to the range window.</summary>
    public double Decay { get; init; } = 2;
}
