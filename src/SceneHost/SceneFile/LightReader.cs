using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads "light": one directional light plus ambient.</summary>
internal static class LightReader
{
    public static LightDesc Read(ObjectReader? l)
    {
        var defaults = new LightDesc();
        if (l is null) return defaults;
        return new LightDesc
        {
            Direction = l.Direction("direction", "[-0.4, -1, -0.3]")?.Normalized() ?? defaults.Direction,
            Color = l.Color("color") ?? defaults.Color,
            Intensity = l.Number("intensity", NumberRule.NonNegative) ?? defaults.Intensity,
            Ambient = l.Number("ambient", NumberRule.NonNegative) ?? defaults.Ambient,
        };
    }
}
