using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads "light": one directional light plus ambient, and its "points" (point lights).</summary>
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
            Points = Points(l),
        };
    }

    private static IReadOnlyList<PointLightDesc> Points(ObjectReader l)
    {
        IReadOnlyList<JsonNode>? items = l.Array("points", "[ { \"position\": [0, 3, 0], \"intensity\": 5 } ]");
        if (items is null) return [];
        var points = new List<PointLightDesc>(items.Count);
        for (int i = 0; i < items.Count; i++)
        {
            if (ObjectReader.Open(items[i], "pointLight", $"point light {i}", l.Diagnostics) is not { } p) continue;
            var defaults = new PointLightDesc();
            if (!p.Has("position"))
                l.Diagnostics.Error(items[i], $"point light {i} has no position", "give it \"position\": [x, y, z] (world units)");
            points.Add(new PointLightDesc
            {
                Position = p.Vec3("position", NumberRule.Any, "[0, 3, 0]") ?? default(Double3),
                Color = p.Color("color") ?? defaults.Color,
                Intensity = p.Number("intensity", NumberRule.NonNegative) ?? defaults.Intensity,
                Range = p.Number("range", NumberRule.Positive) ?? defaults.Range,
                Decay = p.Number("decay", NumberRule.NonNegative) ?? defaults.Decay,
            });
        }
        return points;
    }
}
