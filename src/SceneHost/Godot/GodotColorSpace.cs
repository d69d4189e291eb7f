using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Godot stores albedo, light and background colours sRGB-encoded and linearises them before shading; the
/// renderer works in linear RGB, so every colour crosses here once. Like Godot's Color.SrgbToLinear it does
/// not clamp above 1 (HDR colours stay bright); negative components become 0.
/// </summary>
public static class GodotColorSpace
{
    public static double ToLinear(double encoded)
    {
        if (!(encoded > 0)) return 0;
        return encoded < 0.04045 ? encoded / 12.92 : Math.Pow((encoded + 0.055) / 1.055, 2.4);
    }

    public static Double3 ToLinear(GodotColor c) => new(ToLinear(c.R), ToLinear(c.G), ToLinear(c.B));
}
