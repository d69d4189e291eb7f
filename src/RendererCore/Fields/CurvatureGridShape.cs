using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// The lattice of a <see cref="CurvatureBoundGrid"/> (its box and cell counts), blittable, with the one lookup of a region's
/// largest cell bound over any store of the cells (the grid's own array, or a GPU kernel's device buffer).
/// </summary>
public readonly struct CurvatureGridShape
{
    public readonly Aabb3 Bounds;
    public readonly int NX, NY, NZ;
    public readonly Double3 CellSize;

    public CurvatureGridShape(Aabb3 bounds, int nx, int ny, int nz)
    {
        Bounds = bounds; NX = nx; NY = ny; NZ = nz;
        CellSize = bounds.IsEmpty ? default : new Double3(bounds.Extent.X / nx, bounds.Extent.Y / ny, bounds.Extent.Z / nz);
    }

    /// <summary>Upper bound of ray curvature anywhere in <paramref name="region"/> (0 where the region misses the grid).</summary>
    public double MaxIn<TCells>(in TCells cells, in Aabb3 region) where TCells : struct, IValueList<double>
    {
        if (cells.Count == 0 || !CellRange(in region, out int x0, out int x1, out int y0, out int y1, out int z0, out int z1)) return 0;
        double k = 0;
        for (int iz = z0; iz <= z1; iz++)
        for (int iy = y0; iy <= y1; iy++)
        for (int ix = x0; ix <= x1; ix++)
            k = Math.Max(k, cells[(iz * NY + iy) * NX + ix]);
        return k;
    }

    /// <summary>The cells <paramref name="region"/> touches, as inclusive index ranges per axis; false where it misses the grid.</summary>
    public bool CellRange(in Aabb3 region, out int x0, out int x1, out int y0, out int y1, out int z0, out int z1)
    {
        x0 = x1 = y0 = y1 = z0 = z1 = 0;
        if (!region.Overlaps(Bounds)) return false;
        x0 = CellIndex(region.Min.X, Bounds.Min.X, CellSize.X, NX); x1 = CellIndex(region.Max.X, Bounds.Min.X, CellSize.X, NX);
        y0 = CellIndex(region.Min.Y, Bounds.Min.Y, CellSize.Y, NY); y1 = CellIndex(region.Max.Y, Bounds.Min.Y, CellSize.Y, NY);
        z0 = CellIndex(region.Min.Z, Bounds.Min.Z, CellSize.Z, NZ); z1 = CellIndex(region.Max.Z, Bounds.Min.Z, CellSize.Z, NZ);
        return true;
    }

    private static int CellIndex(double v, double min, double size, int n) =>
        ScalarMath.Clamp((int)Math.Floor((v - min) / size), 0, n - 1);
}
