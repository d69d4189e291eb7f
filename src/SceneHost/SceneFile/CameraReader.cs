using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads "camera": a position aimed either at a point (lookAt/up) or by Euler angles (rotation).</summary>
internal static class CameraReader
{
    public const int MaxResolution = 16384;

    public static CameraDesc Read(ObjectReader? c)
    {
        var defaults = new CameraDesc();
        if (c is null) return defaults;

        Double3? positionRead = c.Vec3("position", example: "[0, 1, 5]");
        Double3 position = positionRead ?? Double3.Zero;
        Affine3 worldFromCamera = Affine3.Translation(position);
        if (c.Has("lookAt") && c.Has("rotation"))
            c.Error("rotation", "the camera gives both 'lookAt' and 'rotation'",
                "keep one: 'lookAt' aims at a point, 'rotation' gives Euler angles in degrees");
        else if (c.Has("lookAt") && ObjectReader.Usable(c, "position", positionRead))
            worldFromCamera = LookAt(c, position) ?? worldFromCamera;
        else if (c.Vec3("rotation", example: "[-10, 0, 0]") is { } rotation)
            worldFromCamera = Affine3.FromTrs(position, rotation, Double3.One);
        if (c.Has("up") && !c.Has("lookAt"))
            c.Error("up", "'up' is used only together with 'lookAt'", "add \"lookAt\": [x, y, z] or remove 'up'");

        double fov = defaults.FovYDegrees;
        if (c.Number("fovY") is { } f)
        {
            if (f > 0 && f < 180) fov = f;
            else c.Error("fovY", $"fovY must lie strictly between 0 and 180 degrees but is {f}", "use a vertical field of view such as 60");
        }

        (int width, int height) = Resolution(c) ?? (defaults.Width, defaults.Height);
        return new CameraDesc
        {
            WorldFromCamera = worldFromCamera,
            FovYDegrees = fov,
            Width = width,
            Height = height,
            SamplesPerPixel = c.Integer("samplesPerPixel", 1) ?? defaults.SamplesPerPixel,
        };
    }

    /// <summary>Camera frame whose −Z points from <paramref name="position"/> to lookAt and whose +Y leans towards up.</summary>
    private static Affine3? LookAt(ObjectReader c, Double3 position)
    {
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
        Double3 right = Double3.Cross(f, u.Normalized());
        if (right.Length() < 1e-9)
        {
            c.Error(c.Has("up") ? "up" : "lookAt", "the view direction (lookAt − position) is parallel to 'up'",
                "give an 'up' vector that is not parallel to the view direction, e.g. [0, 0, -1] when looking straight down");
            return null;
        }
        right = right.Normalized();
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
