using System;
using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Reads "background" (and a metric's "farBackground"): its "type" picks the keys; every type takes a "rotation";
/// equirect images resolve against the scene's folder.
/// </summary>
internal static class BackgroundReader
{
    private static readonly BackgroundKind[] Kinds = [BackgroundKind.Solid, BackgroundKind.Gradient, BackgroundKind.Celestial, BackgroundKind.Equirect, BackgroundKind.Stars];

    public static BackgroundDesc Read(JsonNode? node, SceneDiagnostics d, string baseDirectory, SceneLoadOptions options)
    {
        var defaults = new BackgroundDesc();
        if (node is null) return defaults;
        if (node.Kind != JsonKind.Object)
            return JsonValueReader.TypeErrorRef<BackgroundDesc>(node, d, "an object", "write { \"type\": \"solid\", \"color\": [0, 0, 0] }") ?? defaults;
        if (node.Find("type")?.Value is not { } typeNode)
        {
            d.Error(node, "the background has no 'type'", "add \"type\": one of solid, gradient, celestial, equirect, stars");
            return defaults;
        }
        if (JsonValueReader.Enum(typeNode, d, "background type", Kinds, lowerCase: true) is not { } kind) return defaults;
        string table = kind.ToString().ToLowerInvariant() + "Background";
        ObjectReader b = ObjectReader.Open(node, table, $"a '{kind.ToString().ToLowerInvariant()}' background", d)!;
        double intensity = b.Number("intensity", NumberRule.NonNegative) ?? defaults.Intensity;
        Affine3 worldFromSky = Rotation(b) ?? defaults.WorldFromSky;
        return kind switch
        {
            BackgroundKind.Solid => new BackgroundDesc { Kind = kind, Intensity = intensity, WorldFromSky = worldFromSky, Color = b.Color("color") ?? defaults.Color },
            BackgroundKind.Gradient => new BackgroundDesc
            {
                Kind = kind, Intensity = intensity, WorldFromSky = worldFromSky,
                Top = b.Color("top") ?? defaults.Top,
                Bottom = b.Color("bottom") ?? defaults.Bottom,
                Color = b.Color("horizon") ?? defaults.Color,
            },
            BackgroundKind.Celestial => new BackgroundDesc
            {
                Kind = kind, Intensity = intensity, WorldFromSky = worldFromSky,
                GridSpacingDegrees = b.Number("gridSpacing", NumberRule.NonNegative) ?? defaults.GridSpacingDegrees,
                GridColor = b.Color("gridColor") ?? defaults.GridColor,
                StarDensity = b.Number("starDensity", NumberRule.NonNegative) ?? defaults.StarDensity,
                StarBrightness = b.Number("starBrightness", NumberRule.NonNegative) ?? defaults.StarBrightness,
            },
            BackgroundKind.Stars => new BackgroundDesc
            {
                Kind = kind, Intensity = intensity, WorldFromSky = worldFromSky,
                Color = b.Color("color") ?? new Double3(0, 0, 0),
                Stars = Stars(b),
            },
            _ => Equirect(b, intensity, worldFromSky, baseDirectory, options),
        };
    }

    /// <summary>"stars": the catalogue, each { "direction": [x, y, z], "flux": number or [r, g, b] }.</summary>
    private static StarDesc[] Stars(ObjectReader b)
    {
        const string example = "[{ \"direction\": [0, 0, -1], \"flux\": 1e-4 }]";
        if (b.Get("stars") is null)
        {
            b.Error("stars", "a 'stars' background needs its catalogue 'stars'", $"add \"stars\": {example}");
            return [];
        }
        if (b.Array("stars", example) is not { } items) return [];
        var stars = new List<StarDesc>(items.Count);
        foreach (JsonNode item in items)
        {
            if (ObjectReader.Open(item, "star", "a star", b.Diagnostics) is not { } s) continue;
            Double3? direction = s.Direction("direction", "[0, 0, -1]");
            if (direction is null && !s.Has("direction")) s.Error("direction", "a star has no 'direction'", "add \"direction\": [x, y, z] (the sky's own frame; −z is the image centre unrotated)");
            Double3? flux = s.Get("flux") is { } f
                ? f.Kind == JsonKind.Number
                    ? JsonValueReader.Number(f, b.Diagnostics, "flux", NumberRule.NonNegative) is { } v ? new Double3(v, v, v) : null
                    : JsonValueReader.Color(f, b.Diagnostics, "flux")
                : null;
            if (flux is null && !s.Has("flux")) s.Error("flux", "a star has no 'flux'", "add \"flux\": a number or [r, g, b] (radiance × steradians)");
            if (direction is { } dir && flux is { } fl) stars.Add(new StarDesc(dir, fl));
        }
        return stars.ToArray();
    }

    /// <summary>
    /// "rotation": Euler XYZ degrees like an object's transform (the same <see cref="Affine3.FromTrs"/>), or a number,
    /// the shorthand for [0, number, 0] (degrees about +Y, the equirect form that came first).
    /// </summary>
    private static Affine3? Rotation(ObjectReader b)
    {
        if (b.Get("rotation") is not { } n) return null;
        Double3? degrees = n.Kind switch
        {
            JsonKind.Number => JsonValueReader.Number(n, b.Diagnostics, "rotation") is { } y ? new Double3(0, y, 0) : null,
            JsonKind.Array => JsonValueReader.Vec3(n, b.Diagnostics, "rotation", NumberRule.Any, "[90, 0, 0]"),
            _ => JsonValueReader.TypeError<Double3>(n, b.Diagnostics, "Euler XYZ degrees [x, y, z] or a number (degrees about +Y)",
                "write e.g. [90, 0, 0] (the sky's +Y up turned onto +z) or 30"),
        };
        return degrees is { } r ? Affine3.FromTrs(Double3.Zero, r, Double3.One) : null;
    }

    private static BackgroundDesc Equirect(ObjectReader b, double intensity, Affine3 worldFromSky, string baseDirectory, SceneLoadOptions options)
    {
        var result = new BackgroundDesc { Kind = BackgroundKind.Equirect, Intensity = intensity, WorldFromSky = worldFromSky };
        if (b.Get("file") is null)
        {
            b.Error("file", "an equirect background needs an image 'file'", "add \"file\": \"sky.hdr\" (relative to the scene file's folder)");
            return result;
        }
        if (b.String("file") is not { } file) return result;
        string resolved = Path.GetFullPath(Path.Combine(baseDirectory, file));
        if (Files.ReferencePolicy.Violation(resolved, file) is { } outside)
        {
            b.Error("file", outside, Files.ReferencePolicy.Fix);
            return result;
        }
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
                Kind = BackgroundKind.Equirect, Intensity = intensity, WorldFromSky = worldFromSky,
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
