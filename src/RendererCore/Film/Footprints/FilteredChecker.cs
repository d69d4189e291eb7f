using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Film.Footprints;

/// <summary>
/// The 3-D checker of a material (cells of side s, colour by the parity of ⌊x/s⌋ + ⌊y/s⌋ + ⌊z/s⌋) averaged over a
/// footprint in closed form. The checker is ½(1 + q(x)q(y)q(z)) of the base colour and ½(1 − q q q) of the checker
/// colour, q(t) = ±1 the square wave of ⌊t/s⌋'s parity; over an axis-aligned box the product's mean is the product of
/// the square waves' means, each a difference of the wave's integral (a triangle wave) over the box's width. The box is
/// the footprint parallelogram's axis-aligned bounding box, which is exact for footprints along the checker's axes and
/// wider (blurrier, never aliased) for diagonal ones.
/// </summary>
public static class FilteredChecker
{
    /// <summary>Offset that keeps axis-aligned surfaces (a floor at y = 0) off a cell boundary, as the point lookup does.</summary>
    public const double CellOffset = 1e-7;

    /// <summary>
    /// Weight of the checker colour at <paramref name="position"/> over a box with half-widths <paramref name="halfWidth"/>
    /// (world units per axis): 0 inside an even cell, 1 inside an odd one, ½ where the box spans many cells.
    /// </summary>
    public static double OddWeight(Double3 position, Double3 halfWidth, double scale)
    {
        double q = Wave(position.X / scale + CellOffset, halfWidth.X / scale) * Wave(position.Y / scale + CellOffset, halfWidth.Y / scale)
            * Wave(position.Z / scale + CellOffset, halfWidth.Z / scale);
        return 0.5 * (1 - q);
    }

    /// <summary>Half-widths of the bounding box of the footprint box ±½·scale·(∂p/∂x, ∂p/∂y).</summary>
    public static Double3 HalfWidths(in SurfaceFootprint f) => (Double3.Abs(f.DpDx) + Double3.Abs(f.DpDy)) * (0.5 * f.Scale);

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
