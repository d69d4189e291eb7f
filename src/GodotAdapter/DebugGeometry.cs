using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GodotAdapter;

/// <summary>Which pixels to record for overlays, and the line segments that draw recorded rays.</summary>
public static class DebugGeometry
{
    /// <summary>
    /// A <paramref name="columns"/> × <paramref name="rows"/> grid of pixel centres spread evenly over the film
    /// (each pixel at the centre of its grid cell); empty when either count is not positive.
    /// </summary>
    public static (int X, int Y)[] PixelGrid(int width, int height, int columns, int rows)
    {
        if (columns <= 0 || rows <= 0 || width <= 0 || height <= 0) return [];
        columns = Math.Min(columns, width);
        rows = Math.Min(rows, height);
        var pixels = new (int, int)[columns * rows];
        for (int j = 0; j < rows; j++)
            for (int i = 0; i < columns; i++)
                pixels[j * columns + i] = ((int)((i + 0.5) * width / columns), (int)((j + 0.5) * height / rows));
        return pixels;
    }

    /// <summary>
    /// Line-list vertices (pairs) for recorded rays: every chord of each chain, then — for rays that hit — the
    /// hit normal as a segment of <paramref name="normalLength"/> from the hit point.
    /// </summary>
    public static List<Double3> LineList(IReadOnlyList<DebugRay> rays, double normalLength)
    {
        var v = new List<Double3>();
        foreach (DebugRay ray in rays)
        {
            foreach (RaySeg s in ray.Chain) { v.Add(s.A); v.Add(s.B); }
            if (ray.Hit) { v.Add(ray.HitPosition); v.Add(ray.HitPosition + ray.HitNormal * normalLength); }
        }
        return v;
    }
}
