using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Reads "camera": a position aimed either at a point (lookAt/up) or by Euler angles (rotation), the camera model with
/// the settings that model uses (any other model's setting is an error), the film and its sampling.
/// </summary>
internal static class CameraReader
{
    public const int MaxResolution = 16384;

    public static CameraDesc Read(ObjectReader? c)
    {
        var defaults = new CameraDesc();
        if (c is null) return defaults;

        Double3? positionRead = c.Vec3("position", example: "[0, 1, 5]");
        Double3 position = positionRead ?? Double3.Zero;
        var worldFromCamera = Affine3.Translation(position);
        double? targetDistance = null;
        if (c.Has("lookAt") && c.Has("rotation"))
            c.Error("rotation", "the camera gives both 'lookAt' and 'rotation'",
                "keep one: 'lookAt' aims at a point, 'rotation' gives Euler angles in degrees");
        else if (c.Has("lookAt") && ObjectReader.Usable(c, "position", positionRead))
            worldFromCamera = LookAt(c, position, out targetDistance) ?? worldFromCamera;
        else if (c.Vec3("rotation", example: "[-10, 0, 0]") is { } rotation)
            worldFromCamera = Affine3.FromTrs(position, rotation, Double3.One);
        if (c.Has("up") && !c.Has("lookAt"))
            c.Error("up", "'up' is used only together with 'lookAt'", "add \"lookAt\": [x, y, z] or remove 'up'");

        CameraModelKind model = Model(c);
        RejectForeignSettings(c, model);
        double fov = defaults.FovYDegrees;
        if (c.Number("fovY") is { } f)
        {
            bool fisheye = model is CameraModelKind.FisheyeEquidistant or CameraModelKind.FisheyeEquisolid;
            if (fisheye ? f > 0 && f <= 360 : f > 0 && f < 180) fov = f;
            else if (fisheye) c.Error("fovY", $"a fisheye's fovY must lie in (0, 360] degrees but is {f}", "use the angle the film's height spans, e.g. 180");
            else c.Error("fovY", $"fovY must lie strictly between 0 and 180 degrees but is {f}", "use a vertical field of view such as 60");
        }

        (int width, int height) = Resolution(c) ?? (defaults.Width, defaults.Height);
        var camera = new CameraDesc
        {
            WorldFromCamera = worldFromCamera,
            Model = model,
            FovYDegrees = fov,
            Aperture = c.Number("aperture", NumberRule.NonNegative),
            FocusDistance = c.Number("focusDistance", NumberRule.Positive),
            ViewHeight = c.Number("viewHeight", NumberRule.Positive),
            TargetDistance = targetDistance,
            Width = width,
            Height = height,
            SamplesPerPixel = c.Integer("samplesPerPixel", 1) ?? defaults.SamplesPerPixel,
            Filter = Filter(c.Object("filter", "filter", "the camera's filter")) ?? defaults.Filter,
            Adaptive = Adaptive(c.Object("adaptive", "adaptive", "the camera's adaptive sampling")) ?? defaults.Adaptive,
        };
        if (camera.Adaptive.Enabled && camera.Adaptive.MinSamples > camera.SamplesPerPixel)
            c.Error("adaptive", $"adaptive.minSamples ({camera.Adaptive.MinSamples}) exceeds samplesPerPixel ({camera.SamplesPerPixel}), the cap of every pixel",
                "raise samplesPerPixel (the most samples a pixel may take) or lower minSamples");
        // Problem() reads "what is missing: how to supply it".
        if (FilmCamera.Problem(camera) is { } problem && !c.Diagnostics.HasErrors && problem.IndexOf(": ", StringComparison.Ordinal) is var colon and > 0)
            c.Error("model", problem[..colon], problem[(colon + 2)..] + $"; or choose another model ({FilmCamera.Names})");
        return camera;
    }

    /// <summary>The keys only some models use, with the models that use them.</summary>
    private static readonly (string Key, CameraModelKind[] Models)[] ModelSettings =
    [
        ("fovY", [CameraModelKind.Pinhole, CameraModelKind.ThinLens, CameraModelKind.FisheyeEquidistant, CameraModelKind.FisheyeEquisolid]),
        ("aperture", [CameraModelKind.ThinLens]),
        ("focusDistance", [CameraModelKind.ThinLens]),
        ("viewHeight", [CameraModelKind.Orthographic]),
    ];

    private static CameraModelKind Model(ObjectReader c)
    {
        if (c.Get("model") is not { } n) return CameraModelKind.Pinhole;
        string[] names = Array.ConvertAll(Enum.GetValues<CameraModelKind>(), FilmCamera.Name);
        return JsonValueReader.Choice(n, c.Diagnostics, "camera model", names) is { } name ? FilmCamera.Parse(name)!.Value : CameraModelKind.Pinhole;
    }

    /// <summary>A setting the chosen model does not use is an error at that key, not silently dropped.</summary>
    private static void RejectForeignSettings(ObjectReader c, CameraModelKind model)
    {
        foreach ((string key, CameraModelKind[] models) in ModelSettings)
        {
            if (!c.Has(key) || Array.IndexOf(models, model) >= 0) continue;
            c.ErrorAtKey(key, $"'{key}' does not apply to the {FilmCamera.Name(model)} camera",
                $"remove it, or set \"model\" to one that uses it: {string.Join(", ", Array.ConvertAll(models, FilmCamera.Name))}");
        }
    }

    private static PixelFilter? Filter(ObjectReader? f)
    {
        if (f is null) return null;
        FilterKind kind = (f.Get("type") is { } t ? JsonValueReader.Enum(t, f.Diagnostics, "filter type", Enum.GetValues<FilterKind>(), lowerCase: true) : null) ?? FilterKind.Box;
        double radius = PixelFilter.DefaultRadius(kind);
        if (f.Number("radius", NumberRule.Positive) is { } r)
        {
            if (r <= 8) radius = r;
            else f.Error("radius", $"a filter radius of {r} pixels is wider than 8", "use a radius of about 0.5 to 2 pixels");
        }
        return new PixelFilter(kind, radius);
    }

    private static AdaptiveSampling? Adaptive(ObjectReader? a)
    {
        if (a is null) return null;
        int min = a.Integer("minSamples", 2) ?? 16;
        double target = 0.01;
        if (a.Number("noiseTarget", NumberRule.Positive) is { } t)
        {
            if (t < 1) target = t;
            else a.Error("noiseTarget", $"noiseTarget is the relative standard error at which a pixel stops, so {t} (≥ 1) stops every pixel at once",
                "use a fraction such as 0.01 (1 %)");
        }
        return new AdaptiveSampling(min, target);
    }

    /// <summary>Camera frame whose −Z points from <paramref name="position"/> to lookAt and whose +Y leans towards up.</summary>
    private static Affine3? LookAt(ObjectReader c, Double3 position, out double? distance)
    {
        distance = null;
        Double3? target = c.Vec3("lookAt", example: "[0, 0, 0]");
        Double3? up = c.Has("up") ? c.Direction("up", "[0, 1, 0]") : Double3.UnitY;
        if (target is not { } t || up is not { } u) return null;
        Double3 forward = t - position;
        if (forward.Length() <= 1e-9 * Math.Max(1, position.Length()))
        {
            c.Error("lookAt", "lookAt equals the camera position, so there is no view direction",
                "aim at a point away from 'position'");
            return null;
        }
        Double3 f = forward.Normalized();
        var right = Double3.Cross(f, u.Normalized());
        if (right.Length() < 1e-9)
        {
            c.Error(c.Has("up") ? "up" : "lookAt", "the view direction (lookAt − position) is parallel to 'up'",
                "give an 'up' vector that is not parallel to the view direction, e.g. [0, 0, -1] when looking straight down");
            return null;
        }
        right = right.Normalized();
        distance = forward.Length();
        return Affine3.FromColumns(right, Double3.Cross(right, f), -f, position);
    }

    private static (int, int)? Resolution(ObjectReader c)
    {
        if (c.Get("resolution") is not { } n) return null;
        SceneDiagnostics d = c.Diagnostics;
        if (n.Kind != JsonKind.Array)
            return JsonValueReader.TypeError<(int, int)>(n, d, "an array [width, height]", "write e.g. [640, 360]");
        if (n.Items.Count != 2)
        {
            d.Error(n, $"resolution needs exactly 2 numbers [width, height] but has {n.Items.Count}", "write e.g. [640, 360]");
            return null;
        }
        int? w = JsonValueReader.Integer(n.Items[0], d, "resolution width", 1, MaxResolution);
        int? h = JsonValueReader.Integer(n.Items[1], d, "resolution height", 1, MaxResolution);
        return w is { } ww && h is { } hh ? (ww, hh) : null;
    }
}
