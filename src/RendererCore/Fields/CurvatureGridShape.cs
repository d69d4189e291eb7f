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
        if (cells.Count == 0 || !region.Overlaps(Bounds)) return 0;
        int x0 = CellIndex(region.Min.X, Bounds.Min.X, CellSize.X, NX), x1 = CellIndex(region.Max.X, Bounds.Min.X, CellSize.X, NX);
        int y0 = CellIndex(region.Min.Y, Bounds.Min.Y, CellSize.Y, NY), y1 = CellIndex(region.Max.Y, Bounds.Min.Y, CellSize.Y, NY);
        int z0 = CellIndex(region.Min.Z, Bounds.Min.Z, CellSize.Z, NZ), z1 = CellIndex(region.Max.Z, Bounds.Min.Z, CellSize.Z, NZ);
        double k = 0;
        for (int iz = z0; iz <= z1; iz++)
        for (int iy = y0; iy <= y1; iy++)
        for (int ix = x0; ix <= x1; ix++)
            k = Math.Max(k, cells[(iz * NY + iy) * NX + ix]);
        return k;
    }

    private static int CellIndex(double v, double min, double size, int n) =>
        ScalarMath.Clamp((int)Math.Floor((v - min) / size), 0, n - 1);
}
