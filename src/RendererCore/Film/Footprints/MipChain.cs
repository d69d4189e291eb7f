using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// A linear-RGB image and its box-filtered pyramid (each level averages 2×2 texels of the one below; an odd edge
/// repeats its last texel), read over a footprint: the footprint's two axes in level-0 texels pick the level whose
/// texels match the shorter axis (at most <see cref="MaxAnisotropy"/> times shorter than the longer one) and up to that
/// many taps along the longer axis, each bilinear within a level and linear between two levels (trilinear). A
/// footprint within one texel reads level 0 bilinearly, as an unfiltered lookup would. X always wraps; y wraps
/// (textures) or clamps (an equirect sky's poles).
/// </summary>
public sealed class MipChain
{
    /// <summary>Largest ratio of footprint axes filtered without blurring the shorter one, and the most taps per lookup.</summary>
    public const int MaxAnisotropy = 8;

    private readonly float[][] _levels;
    private readonly int[] _widths, _heights;
    private readonly bool _wrapY;

    /// <summary>The pyramid of <paramref name="rgb"/> (row-major, 3 floats per texel, top row first).</summary>
    public MipChain(float[] rgb, int width, int height, bool wrapY)
    {
        _wrapY = wrapY;
        int count = 1;
        for (int w = width, h = height; w > 1 || h > 1; w = (w + 1) / 2, h = (h + 1) / 2) count++;
        _levels = new float[count][]; _widths = new int[count]; _heights = new int[count];
        _levels[0] = rgb; _widths[0] = width; _heights[0] = height;
        for (int l = 1; l < count; l++)
        {
            int pw = _widths[l - 1], ph = _heights[l - 1], w = (pw + 1) / 2, h = (ph + 1) / 2;
            float[] src = _levels[l - 1], dst = new float[3 * w * h];
            for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++)
            for (int k = 0; k < 3; k++)
            {
                int x0 = 2 * x, y0 = 2 * y, x1 = Math.Min(x0 + 1, pw - 1), y1 = Math.Min(y0 + 1, ph - 1);
                dst[3 * (y * w + x) + k] = 0.25f * (src[3 * (y0 * pw + x0) + k] + src[3 * (y0 * pw + x1) + k] + src[3 * (y1 * pw + x0) + k] + src[3 * (y1 * pw + x1) + k]);
            }
            _levels[l] = dst; _widths[l] = w; _heights[l] = h;
        }
    }

    public int Levels => _levels.Length;

    /// <summary>
    /// The image averaged over the footprint centred at level-0 texel coordinates (<paramref name="x"/>, <paramref name="y"/>)
    /// (texel i spans [i, i + 1)) whose box has edge vectors (<paramref name="ax"/>, <paramref name="ay"/>) and
    /// (<paramref name="bx"/>, <paramref name="by"/>) in texels.
    /// </summary>
    public Double3 Sample(double x, double y, double ax, double ay, double bx, double by)
    {
        double la = Math.Sqrt(ax * ax + ay * ay), lb = Math.Sqrt(bx * bx + by * by);
        if (!double.IsFinite(la) || !double.IsFinite(lb)) return Average();
        if (la < lb) { (ax, bx) = (bx, ax); (ay, by) = (by, ay); (la, lb) = (lb, la); }
        if (la <= 1) return Bilinear(0, x, y);
        double minor = Math.Max(lb, la / MaxAnisotropy);
        int taps = Math.Clamp((int)Math.Ceiling(la / minor), 1, MaxAnisotropy);
        double level = Math.Log2(Math.Max(minor, 1));
        Double3 sum = default;
        for (int i = 0; i < taps; i++)
        {
            double t = (i + 0.5) / taps - 0.5;
            sum += Trilinear(level, x + t * ax, y + t * ay);
        }
        return sum / taps;
    }

    /// <summary>The top of the pyramid: the image's mean (as the top level has it, odd edges weighted as repeated).</summary>
    public Double3 Average()
    {
        float[] top = _levels[^1];
        return new Double3(top[0], top[1], top[2]);
    }

    private Double3 Trilinear(double level, double x, double y)
    {
        if (level >= _levels.Length - 1) return Average();
        int l0 = (int)level;
        double f = level - l0;
        Double3 a = Bilinear(l0, x, y);
        return f == 0 ? a : Double3.Lerp(a, Bilinear(l0 + 1, x, y), f);
    }

    /// <summary>Bilinear read of level <paramref name="l"/> at level-0 texel coordinates (texel centres at i + ½ of each level).</summary>
    private Double3 Bilinear(int l, double x, double y)
    {
        int w = _widths[l], h = _heights[l];
        double fx = x * w / _widths[0] - 0.5, fy = y * h / _heights[0] - 0.5;
        double x0f = Math.Floor(fx), y0f = Math.Floor(fy), tx = fx - x0f, ty = fy - y0f;
        int x0 = Wrap((long)x0f, w), x1 = x0 + 1 == w ? 0 : x0 + 1;
        int y0, y1;
        if (_wrapY) { y0 = Wrap((long)y0f, h); y1 = y0 + 1 == h ? 0 : y0 + 1; }
        else { y0 = (int)Math.Clamp(y0f, 0, h - 1); y1 = (int)Math.Clamp(y0f + 1, 0, h - 1); }
        float[] p = _levels[l];
        Double3 T(int xi, int yi) { int o = 3 * (yi * w + xi); return new Double3(p[o], p[o + 1], p[o + 2]); }
        return (T(x0, y0) * (1 - tx) + T(x1, y0) * tx) * (1 - ty) + (T(x0, y1) * (1 - tx) + T(x1, y1) * tx) * ty;
    }

    private static int Wrap(long i, int n) { long m = i % n; return (int)(m < 0 ? m + n : m); }
}
