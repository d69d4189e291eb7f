using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads a field's "transform": position, Euler XYZ rotation in degrees, scale (number or [sx, sy, sz]).</summary>
internal static class TransformReader
{
    public static Affine3 Read(ObjectReader? t)
    {
        if (t is null) return Affine3.Identity;
        Double3 position = t.Vec3("position", example: "[0, 0, 0]") ?? Double3.Zero;
        Double3 rotation = t.Vec3("rotation", example: "[0, 45, 0]") ?? Double3.Zero;
        Double3 scale = Scale(t) ?? Double3.One;
        return Affine3.FromTrs(position, rotation, scale);
    }

    private static Double3? Scale(ObjectReader t)
    {
        if (t.Get("scale") is not { } n) return null;
        if (n.Kind == JsonKind.Number)
            return JsonValueReader.Number(n, t.Diagnostics, "scale", NumberRule.NonZero) is { } s ? new Double3(s, s, s) : null;
        if (n.Kind == JsonKind.Array)
            return JsonValueReader.Vec3(n, t.Diagnostics, "scale", NumberRule.NonZero, "[1, 1, 1]");
        return JsonValueReader.TypeError<Double3>(n, t.Diagnostics, "a number or an array of 3 numbers", "write e.g. 2 or [1, 2, 1]");
    }
}
