using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Per-cell upper bounds Kmax of |∇n|/n — which bounds the curvature of any ray through the cell, since
/// a ray's curvature is |∇n − (∇n·t)t|/n ≤ |∇n|/n. Built over the union of field supports; outside it
/// n ≡ 1 and rays are straight, so the bound there is exactly 0.
/// </summary>
/// <remarks>
/// For a <see cref="FieldSystem"/> each cell's bound is analytic: max|∇n| / min n over the cell from every
/// touching field's profile range (<see cref="FieldSystem.TryBoundIn"/>), a true upper bound. Otherwise (any
/// other field type, or a cell touched by an Expression or Eaton field) it is the maximum over a 3×3×3 lattice
/// of samples plus a Lipschitz margin (the largest change between neighbouring samples), times
/// <see cref="SafetyFactor"/>: an estimate, not a proof — it misses fields smaller than the sample spacing.
/// </remarks>
public sealed class CurvatureBoundGrid
{
    public const double SafetyFactor = 1.25;
    private const int SamplesPerAxis = 3;

    private readonly double[] _kmax;
    /// <summary>
    /// Range maxima along x (a sparse table per row of cells): level L holds, at each cell, the maximum of the 2^L cells
    /// from it along its row (fewer at the row's end), so any run of a row is the maximum of two overlapping entries.
    /// </summary>
    private readonly double[][] _rowMax;

    /// <summary>The lattice (box, cell counts and size), blittable for GPU kernels.</summary>
    public CurvatureGridShape Shape { get; }
    public Aabb3 Bounds => Shape.Bounds;
    public int NX => Shape.NX;
    public int NY => Shape.NY;
    public int NZ => Shape.NZ;
    public Double3 CellSize => Shape.CellSize;

    /// <summary>The cells' bounds, x fastest then y then z (what <see cref="CurvatureGridShape.MaxIn"/> indexes).</summary>
    public ReadOnlySpan<double> Cells => _kmax;

    /// <summary>The largest cell bound (0 for a field-free scene).</summary>
    public double GlobalMax { get; }

    private CurvatureBoundGrid(Aabb3 bounds, int nx, int ny, int nz, double[] kmax)
    {
        Shape = new CurvatureGridShape(bounds, nx, ny, nz); _kmax = kmax;
        _rowMax = RowMaxima(kmax, nx);
        double g = 0;
        foreach (double k in kmax) g = Math.Max(g, k);
        GlobalMax = g;
    }

    /// <summary>A grid for a scene without fields: every bound is 0.</summary>
    public static CurvatureBoundGrid Empty { get; } = new(Aabb3.Empty, 0, 0, 0, []);

    /// <summary>Builds the grid over <paramref name="bounds"/> with at most <paramref name="maxCellsPerAxis"/> cells on the longest axis.</summary>
    public static CurvatureBoundGrid Build<TField>(in TField field, Aabb3 bounds, int maxCellsPerAxis = 24)
        where TField : struct, IRefractiveIndexField => BuildCore(in field, bounds, maxCellsPerAxis, null);

    /// <summary>
    /// Builds the grid for a snapshot's <see cref="FieldSystem"/>: each cell's Kmax is the rigorous
    /// max|∇n| / min n of <see cref="FieldSystem.TryBoundIn"/>, and only cells touched by fields without an
    /// analytic bound (Expression, Eaton) fall back to the sampled estimate.
    /// </summary>
    public static CurvatureBoundGrid Build(in FieldSystem field, Aabb3 bounds, int maxCellsPerAxis = 24) =>
        BuildCore(in field, bounds, maxCellsPerAxis, field);

    private static CurvatureBoundGrid BuildCore<TField>(in TField field, Aabb3 bounds, int maxCellsPerAxis, FieldSystem? analytic)
        where TField : struct, IRefractiveIndexField
    {
        if (bounds.IsEmpty || !bounds.Min.IsFinite() || !bounds.Max.IsFinite()) return Empty;
        Double3 e = bounds.Extent;
        double longest = Math.Max(e.MaxComponent(), 1e-12);
        int Cells(double len) => Math.Clamp((int)Math.Ceiling(maxCellsPerAxis * len / longest), 1, maxCellsPerAxis);
        int nx = Cells(e.X), ny = Cells(e.Y), nz = Cells(e.Z);
        var cell = new Double3(e.X / nx, e.Y / ny, e.Z / nz);
        double[] kmax = new double[nx * ny * nz];
        Span<double> samples = stackalloc double[SamplesPerAxis * SamplesPerAxis * SamplesPerAxis];

        for (int iz = 0; iz < nz; iz++)
        for (int iy = 0; iy < ny; iy++)
        for (int ix = 0; ix < nx; ix++)
        {
            Double3 origin = bounds.Min + Double3.Mul(new Double3(ix, iy, iz), cell);
            double max = 0, lipschitz = 0;
            for (int sz = 0; sz < SamplesPerAxis; sz++)
            for (int sy = 0; sy < SamplesPerAxis; sy++)
            for (int sx = 0; sx < SamplesPerAxis; sx++)
            {
                var f = new Double3(sx, sy, sz) / (SamplesPerAxis - 1);
                double n = field.IndexAt(origin + Double3.Mul(f, cell), out Double3 g);
                double k = n > 0 ? g.Length() / n : double.PositiveInfinity;
                int s = (sz * SamplesPerAxis + sy) * SamplesPerAxis + sx;
                samples[s] = k;
                max = Math.Max(max, k);
                if (sx > 0) lipschitz = Math.Max(lipschitz, Math.Abs(k - samples[s - 1]));
                if (sy > 0) lipschitz = Math.Max(lipschitz, Math.Abs(k - samples[s - SamplesPerAxis]));
                if (sz > 0) lipschitz = Math.Max(lipschitz, Math.Abs(k - samples[s - SamplesPerAxis * SamplesPerAxis]));
            }
            // Any point is within half a spacing of a sample; one full neighbour change over-covers that.
            double bound = (max + lipschitz) * SafetyFactor;
            // The analytic bound holds everywhere in the cell by construction; the tiny factor covers rounding.
            if (analytic is { } fs && fs.TryBoundIn(new Aabb3(origin, origin + cell), out double gMax, out double nMin) && nMin > 0)
                bound = gMax / nMin * (1 + 1e-9);
            kmax[(iz * ny + iy) * nx + ix] = bound;
        }
        return new CurvatureBoundGrid(bounds, nx, ny, nz, kmax);
    }

    /// <summary>Upper bound of ray curvature anywhere in <paramref name="region"/> (0 where the region misses the grid).</summary>
    /// <remarks>
    /// The maximum over the same cells as <see cref="CurvatureGridShape.MaxIn"/> (which GPU kernels run), the same bits
    /// (Math.Max is exact, commutative and associative, NaN-propagating, +0 above −0), but two reads per row of cells
    /// instead of one per cell: a segment's region often spans most of the grid, where the per-cell walk was the GRIN
    /// transport's largest cost.
    /// </remarks>
    public double MaxCurvatureIn(in Aabb3 region)
    {
        if (_kmax.Length == 0 || !Shape.CellRange(in region, out int x0, out int x1, out int y0, out int y1, out int z0, out int z1)) return 0;
        int nx = Shape.NX, ny = Shape.NY, run = x1 - x0 + 1;
        int level = 31 - System.Numerics.BitOperations.LeadingZeroCount((uint)run), width = 1 << level;
        double[] table = _rowMax[level];
        double k = 0;
        for (int iz = z0; iz <= z1; iz++)
        for (int iy = y0; iy <= y1; iy++)
        {
            int row = (iz * ny + iy) * nx;
            k = Math.Max(k, Math.Max(table[row + x0], table[row + x1 - width + 1]));
        }
        return k;
    }

    /// <summary>The sparse tables of <see cref="_rowMax"/>: level 0 is the cells themselves.</summary>
    private static double[][] RowMaxima(double[] cells, int nx)
    {
        int levels = nx == 0 ? 1 : 32 - System.Numerics.BitOperations.LeadingZeroCount((uint)nx);
        double[][] tables = new double[levels][];
        tables[0] = cells;
        for (int level = 1; level < levels; level++)
        {
            double[] below = tables[level - 1], t = new double[cells.Length];
            int half = 1 << (level - 1);
            for (int i = 0; i < cells.Length; i++)
            {
                int x = i % nx;
                t[i] = x + half < nx ? Math.Max(below[i], below[i + half]) : below[i];
            }
            tables[level] = t;
        }
        return tables;
    }

    /// <summary>Bound of the cell containing <paramref name="p"/> (0 outside the grid).</summary>
    public double MaxCurvatureAt(Double3 p) => Bounds.Contains(p) ? MaxCurvatureIn(new Aabb3(p, p)) : 0;
}
