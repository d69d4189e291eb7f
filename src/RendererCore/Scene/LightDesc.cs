using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>One directional light, any number of point lights, and a constant ambient term.</summary>
public sealed record LightDesc
{
    /// <summary>Direction the light travels (from the light towards the scene).</summary>
    public Double3 Direction { get; init; } = new Double3(-0.4, -1, -0.3).Normalized();
    public Double3 Color { get; init; } = new(1, 1, 1);
    public double Intensity { get; init; } = 1;
    public double Ambient { get; init; } = 0.15;
    /// <summary>Point lights besides the directional one, each casting its own shadows.</summary>
    public System.Collections.Generic.IReadOnlyList<PointLightDesc> Points { get; init; } = [];
}
