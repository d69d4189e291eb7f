using System;
using System.IO;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads "background": its "type" picks the keys; equirect images resolve against the scene's folder.</summary>
internal static class BackgroundReader
{
    private static readonly BackgroundKind[] Kinds = [BackgroundKind.Solid, BackgroundKind.Gradient, BackgroundKind.Celestial, BackgroundKind.Equirect];

    public static BackgroundDesc Read(JsonNode? node, SceneDiagnostics d, string baseDirectory, SceneLoadOptions options)
    {
        var defaults = new BackgroundDesc();
        if (node is null) return defaults;
        if (node.Kind != JsonKind.Object)
            return JsonValueReader.TypeErrorRef<BackgroundDesc>(node, d, "an object", "write { \"type\": \"solid\", \"color\": [0, 0, 0] }") ?? defaults;
        if (node.Find("type")?.Value is not { } typeNode)
        {
            d.Error(node, "the background has no 'type'", "add \"type\": one of solid, gradient, celestial, equirect");
            return defaults;
        }
        if (JsonValueReader.Enum(typeNode, d, "background type", Kinds, lowerCase: true) is not { } kind) return defaults;
        string table = kind.ToString().ToLowerInvariant() + "Background";
        ObjectReader b = ObjectReader.Open(node, table, $"a '{kind.ToString().ToLowerInvariant()}' background", d)!;
        double intensity = b.Number("intensity", NumberRule.NonNegative) ?? defaults.Intensity;
        return kind switch
        {
            BackgroundKind.Solid => new BackgroundDesc { Kind = kind, Intensity = intensity, Color = b.Color("color") ?? defaults.Color },
            BackgroundKind.Gradient => new BackgroundDesc
            {
                Kind = kind, Intensity = intensity,
                Top = b.Color("top") ?? defaults.Top,
                Bottom = b.Color("bottom") ?? defaults.Bottom,
                Color = b.Color("horizon") ?? defaults.Color,
            },
            BackgroundKind.Celestial => new BackgroundDesc
            {
                Kind = kind, Intensity = intensity,
                GridSpacingDegrees = b.Number("gridSpacing", NumberRule.NonNegative) ?? defaults.GridSpacingDegrees,
                GridColor = b.Color("gridColor") ?? defaults.GridColor,
                StarDensity = b.Number("starDensity", NumberRule.NonNegative) ?? defaults.StarDensity,
                StarBrightness = b.Number("starBrightness", NumberRule.NonNegative) ?? defaults.StarBrightness,
            },
            _ => Equirect(b, intensity, baseDirectory, options),
        };
    }

    private static BackgroundDesc Equirect(ObjectReader b, double intensity, string baseDirectory, SceneLoadOptions options)
    {
        double rotation = b.Number("rotation") ?? 0;
        var result = new BackgroundDesc { Kind = BackgroundKind.Equirect, Intensity = intensity, RotationDegrees = rotation };
        if (b.Get("file") is null)
        {
            b.Error("file", "an equirect background needs an image 'file'", "add \"file\": \"sky.hdr\" (relative to the scene file's folder)");
            return result;
        }
        if (b.String("file") is not { } file) return result;
        string resolved = Path.GetFullPath(Path.Combine(baseDirectory, file));
        if (!File.Exists(resolved))
        {
            b.Error("file", $"the image file '{resolved}' does not exist",
                "check the name; relative paths are resolved against the scene file's folder");
            return result;
        }
        if (options.LoadImage is null) return result;
        try
        {
            (float[] rgb, int width, int height) = options.LoadImage(resolved);
            if (width <= 0 || height <= 0 || rgb.Length != 3L * width * height)
            {
                b.Error("file", $"the image '{resolved}' decoded to {rgb.Length} floats for {width}×{height} pixels (expected 3 per pixel)",
                    "re-save the image as RGB");
                return result;
            }
            return new BackgroundDesc
            {
                Kind = BackgroundKind.Equirect, Intensity = intensity, RotationDegrees = rotation,
                ImagePixels = rgb, ImageWidth = width, ImageHeight = height,
            };
        }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            b.Error("file", $"cannot load the image '{resolved}': {e.Message}", "use a readable .hdr, .png or .jpg image");
            return result;
        }
    }
}
