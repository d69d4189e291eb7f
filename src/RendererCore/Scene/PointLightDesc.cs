using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// An isotropic point light: a surface at distance r from it, its normal at angle θ to the light, receives
/// Color·Intensity·cos θ / r² (inverse-square falloff; docs/SCENE_FORMAT.md "Lights").
/// </summary>
public sealed record PointLightDesc
{
    /// <summary>Where the light sits (world units).</summary>
    public Double3 Position { get; init; }
    public Double3 Color { get; init; } = new(1, 1, 1);
    /// <summary>Radiant intensity: the irradiance at unit distance, head-on.</summary>
    public double Intensity { get; init; } = 1;
}
