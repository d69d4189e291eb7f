using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// The 3-D checker of a material (cells of side s, colour by the parity of ⌊x/s⌋ + ⌊y/s⌋ + ⌊z/s⌋) averaged over a
/// footprint box p + α·a + β·b (α, β ∈ [−½, ½], a and b the box's edges). The checker is ½(1 + q(x)q(y)q(z)) of the
/// base colour and ½(1 − q q q) of the checker colour, q(t) = ±1 the square wave of ⌊t/s⌋'s parity. Along a line of
/// the box the product q q q is piecewise constant between the cell boundaries each coordinate crosses, so its mean along
/// the edge that crosses more cells is summed exactly (three merged sequences of crossings). As the line slides across
/// the other edge its mean jumps only where one of its two ends crosses a cell boundary and is continuous and piecewise
/// linear in between (its crossings move linearly), with kinks where an end crosses a boundary or two axes' crossings
/// swap order along it. The box is cut at all those events and each piece, where the mean is linear, is integrated
/// exactly by its midpoint: the box mean is exact to rounding for any parallelogram. The cuts make
/// the mean a continuous function of the box, the same to rounding whichever edge is summed exactly, so two transports
/// whose bundles agree to rounding filter alike. A box crossing more cells than <see cref="MaxCrossings"/> allows uses
/// the closed form over the box's axis-aligned bounding box instead (per-axis means of q multiply there: a triangle
/// wave's differences), which is blurrier for skewed boxes but is then near grey anyway.
/// </summary>
public static class FilteredChecker
{
    /// <summary>Offset that keeps axis-aligned surfaces (a floor at y = 0) off a cell boundary, as the point lookup does.</summary>
    public const double CellOffset = 1e-7;
    /// <summary>Most cell crossings summed per lookup (lines × crossings per line) before the bounding-box closed form is used.</summary>
    public const int MaxCrossings = 512;

    /// <summary>
    /// Weight of the checker colour over the footprint <paramref name="f"/> centred at <paramref name="position"/>:
    /// 0 inside an even cell, 1 inside an odd one, ½ where the box spans many cells.
    /// </summary>
    public static double OddWeight(Double3 position, in SurfaceFootprint f, double scale)
    {
        Double3 a = f.DpDx * f.Scale, b = f.DpDy * f.Scale;
        double ca = Cells(a, scale), cb = Cells(b, scale);
        if (cb > ca) { (a, b) = (b, a); (ca, cb) = (cb, ca); }
        Span<double> cuts = stackalloc double[MaxCuts];
        int n = 0;
        cuts[n++] = -0.5;
        if (!double.IsFinite(ca) || !double.IsFinite(cb) || !EndCrossings(position, a, b, scale, cuts, ref n) || !Swaps(position, a, b, scale, cuts, ref n))
            return OddWeight(position, (Double3.Abs(a) + Double3.Abs(b)) * 0.5, scale);
        cuts[n++] = 0.5;
        Span<double> sorted = cuts[..n];
        sorted.Sort();
        if ((ca + 3) * (n - 1) > MaxCrossings) return OddWeight(position, (Double3.Abs(a) + Double3.Abs(b)) * 0.5, scale);
        double sum = 0;
        for (int j = 0; j + 1 < n; j++)
        {
            double width = sorted[j + 1] - sorted[j];
            if (width > 0) sum += width * LineMean(position + b * (sorted[j] + 0.5 * width), a, scale);
        }
        return 0.5 * (1 - sum);
    }

    /// <summary>Most cuts across a box (its two sides and the events between) before the bounding-box form is used.</summary>
    private const int MaxCuts = 256;

    /// <summary>
    /// Appends to <paramref name="cuts"/> each β ∈ (−½, ½) where an end p ± ½a of the line p + β·b + α·a crosses a cell
    /// boundary (there its mean over α jumps, or where a moves along that axis, has a kink); false when there are more than fit.
    /// </summary>
    private static bool EndCrossings(Double3 p, Double3 a, Double3 b, double scale, Span<double> cuts, ref int n)
    {
        for (int i = 0; i < 3; i++)
        {
            double rate = b[i] / scale;
            if (rate == 0) continue;
            for (int end = -1; end <= 1; end += 2)
            {
                if (end == 1 && a[i] == 0) break; // both ends cross together
                double u = (p[i] + 0.5 * end * a[i]) / scale + CellOffset, reach = 0.5 * Math.Abs(rate);
                double first = Math.Ceiling(u - reach), last = Math.Floor(u + reach);
                if (last - first + 1 > cuts.Length - 1 - n) return false;
                for (double k = first; k <= last; k++)
                {
                    double beta = (k - u) / rate;
                    if (beta > -0.5 && beta < 0.5) cuts[n++] = beta;
                }
            }
        }
        return true;
    }

    /// <summary>
    /// Weight of the checker colour at <paramref name="position"/> over an axis-aligned box with half-widths
    /// <paramref name="halfWidth"/> (world units per axis).
    /// </summary>
    public static double OddWeight(Double3 position, Double3 halfWidth, double scale)
    {
        double q = Wave(position.X / scale + CellOffset, halfWidth.X / scale) * Wave(position.Y / scale + CellOffset, halfWidth.Y / scale)
            * Wave(position.Z / scale + CellOffset, halfWidth.Z / scale);
        return 0.5 * (1 - q);
    }

    /// <summary>
    /// Appends each β ∈ (−½, ½) where, on the line p + β·b + α·a (α ∈ (−½, ½)), a boundary crossing of one axis meets one
    /// of another (the two swap order there and the line's mean has a kink); false when there are more than fit.
    /// </summary>
    private static bool Swaps(Double3 p, Double3 a, Double3 b, double scale, Span<double> cuts, ref int n)
    {
        for (int i = 0; i < 3; i++)
        for (int j = i + 1; j < 3; j++)
        {
            double ai = a[i] / scale, aj = a[j] / scale, bi = b[i] / scale, bj = b[j] / scale, det = aj * bi - ai * bj;
            if (ai == 0 || aj == 0 || det == 0) continue;
            // Line coordinates u(α, β) = u0 + a·α + b·β over the box: the integers each axis passes there.
            double ui = p[i] / scale + CellOffset, uj = p[j] / scale + CellOffset;
            double ri = 0.5 * (Math.Abs(ai) + Math.Abs(bi)), rj = 0.5 * (Math.Abs(aj) + Math.Abs(bj));
            double ki0 = Math.Ceiling(ui - ri), ki1 = Math.Floor(ui + ri), kj0 = Math.Ceiling(uj - rj), kj1 = Math.Floor(uj + rj);
            if ((ki1 - ki0 + 1) * (kj1 - kj0 + 1) > cuts.Length - 1 - n) return false;
            for (double k = ki0; k <= ki1; k++)
            for (double m = kj0; m <= kj1; m++)
            {
                // ui + ai·α + bi·β = k and uj + aj·α + bj·β = m.
                double beta = (aj * (k - ui) - ai * (m - uj)) / det, alpha = (k - ui - bi * beta) / ai;
                if (beta > -0.5 && beta < 0.5 && alpha > -0.5 && alpha < 0.5) cuts[n++] = beta;
            }
        }
        return true;
    }

    /// <summary>Cell boundaries an edge crosses, summed over the axes.</summary>
    private static double Cells(Double3 edge, double scale) => (Math.Abs(edge.X) + Math.Abs(edge.Y) + Math.Abs(edge.Z)) / scale;

    /// <summary>Mean of q(x)q(y)q(z) along p + α·a, α ∈ [−½, ½]: the signed lengths between the merged cell crossings.</summary>
    private static double LineMean(Double3 p, Double3 a, double scale)
    {
        Span<double> next = stackalloc double[3], step = stackalloc double[3];
        double sign = 1;
        for (int i = 0; i < 3; i++)
        {
            double u = (p[i] - 0.5 * a[i]) / scale + CellOffset, rate = a[i] / scale;
            sign *= (((long)Math.Floor(u)) & 1) == 0 ? 1 : -1;
            if (rate == 0) { next[i] = double.PositiveInfinity; step[i] = 0; continue; }
            step[i] = 1 / Math.Abs(rate);
            // α (from −½) of the first boundary ahead: the next integer above u going up, ⌊u⌋ itself going down.
            double gap = rate > 0 ? Math.Floor(u) + 1 - u : u - Math.Floor(u);
            next[i] = gap * step[i] - 0.5;
        }
        double at = -0.5, total = 0;
        while (true)
        {
            int k = next[0] <= next[1] ? (next[0] <= next[2] ? 0 : 2) : (next[1] <= next[2] ? 1 : 2);
            double end = Math.Min(next[k], 0.5);
            total += sign * (end - at);
            if (end >= 0.5) return total;
            at = end; sign = -sign; next[k] += step[k];
        }
    }
    /// <summary>Mean of the square wave q over [u − w, u + w] (u, w in cells); q(u) itself where w is below rounding.</summary>
    private static double Wave(double u, double w)
    {
        if (!(w > 1e-9)) return (((long)Math.Floor(u)) & 1) == 0 ? 1 : -1;
        return (Integral(u + w) - Integral(u - w)) / (2 * w);
    }

    /// <summary>∫₀ᵘ q: a triangle wave of period 2 rising from 0 to 1 over the even cell [0, 1) and back over [1, 2).</summary>
    private static double Integral(double u)
    {
        double m = u - 2 * Math.Floor(u / 2);
        return 1 - Math.Abs(m - 1);
    }
}
