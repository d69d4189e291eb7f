using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Footprints;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Bilinear texture lookup with wrap-around (glTF's default REPEAT), texel centres at (i + ½)/size.</summary>
public static class TextureSampling
{
    /// <summary>Linear RGB at (u, v); v = 0 is the top row.</summary>
    public static Double3 Bilinear(TextureDesc t, double u, double v)
    {
        if (!double.IsFinite(u) || !double.IsFinite(v)) return Texel(t, 0, 0);
        double x = u * t.Width - 0.5, y = v * t.Height - 0.5;
        double fx = Math.Floor(x), fy = Math.Floor(y);
        double ax = x - fx, ay = y - fy;
        int x0 = Wrap((long)fx, t.Width), y0 = Wrap((long)fy, t.Height);
        int x1 = x0 + 1 == t.Width ? 0 : x0 + 1, y1 = y0 + 1 == t.Height ? 0 : y0 + 1;
        return (Texel(t, x0, y0) * (1 - ax) + Texel(t, x1, y0) * ax) * (1 - ay)
             + (Texel(t, x0, y1) * (1 - ax) + Texel(t, x1, y1) * ax) * ay;
    }

    /// <summary>Pyramids of the textures read over footprints, built on first use (once per texture, not per ray).</summary>
    private static readonly ConditionalWeakTable<TextureDesc, MipChain> Pyramids = new();

    /// <summary>
    /// Linear RGB at (u, v) averaged over a footprint (<see cref="MipChain"/>): the sample's box has UV edge vectors
    /// scale·(∂u/∂x, ∂v/∂x) and scale·(∂u/∂y, ∂v/∂y). Without a footprint with UVs, <see cref="Bilinear"/>.
    /// </summary>
    public static Double3 Filtered(TextureDesc t, double u, double v, in SurfaceFootprint f)
    {
        if (!f.IsValid || !f.HasUv) return Bilinear(t, u, v);
        if (!double.IsFinite(u) || !double.IsFinite(v)) return Texel(t, 0, 0);
        MipChain mips = Pyramids.GetValue(t, static d => new MipChain(d.Pixels, d.Width, d.Height, wrapY: true));
        double s = f.Scale;
        return mips.Sample(u * t.Width, v * t.Height, s * f.DuDx * t.Width, s * f.DvDx * t.Height, s * f.DuDy * t.Width, s * f.DvDy * t.Height);
    }

    private static int Wrap(long i, int n) { long m = i % n; return (int)(m < 0 ? m + n : m); }

    private static Double3 Texel(TextureDesc t, int x, int y)
    {
        int o = 3 * (y * t.Width + x);
        return new Double3(t.Pixels[o], t.Pixels[o + 1], t.Pixels[o + 2]);
    }
}
