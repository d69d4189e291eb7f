using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Optional cached grid of n and ∇n at grid nodes with trilinear lookup (charter's CachedFieldGrid). Outside
/// the grid the index is the vacuum value 1. The build measures its own error against the analytic field.
/// </summary>
public sealed class CachedFieldGrid
{
    private readonly float[] _data; // per node: n, ∂x n, ∂y n, ∂z n

    public Aabb3 Bounds { get; }
    /// <summary>Nodes per axis.</summary>
    public int NX { get; }
    public int NY { get; }
    public int NZ { get; }
    private readonly Double3 _invSpacing;

    /// <summary>Largest |n_grid − n| seen at the error probe points.</summary>
    public double MeasuredIndexError { get; private set; }
    /// <summary>Largest |∇n_grid − ∇n| seen at the error probe points.</summary>
    public double MeasuredGradientError { get; private set; }
    /// <summary>Number of probe points behind the two measured errors.</summary>
    public int ErrorProbeCount { get; private set; }

    private CachedFieldGrid(Aabb3 bounds, int nx, int ny, int nz, float[] data)
    {
        Bounds = bounds; NX = nx; NY = ny; NZ = nz; _data = data;
        Double3 e = bounds.Extent;
        _invSpacing = new Double3((nx - 1) / e.X, (ny - 1) / e.Y, (nz - 1) / e.Z);
    }

    /// <summary>Samples <paramref name="field"/> on a grid over <paramref name="bounds"/> with <paramref name="resolution"/> nodes on the longest axis.</summary>
    public static CachedFieldGrid Build<TField>(in TField field, Aabb3 bounds, int resolution, int errorProbes = 4096, ulong seed = 1)
        where TField : struct, IRefractiveIndexField
    {
        if (resolution < 2) throw new ArgumentOutOfRangeException(nameof(resolution), "A field grid needs at least 2 nodes per axis.");
        if (bounds.IsEmpty) bounds = new Aabb3(-Double3.One, Double3.One);
        Double3 e = bounds.Extent;
        double longest = e.MaxComponent();
        bounds = new Aabb3(bounds.Min, bounds.Min + Double3.Max(e, new Double3(longest, longest, longest) * 1e-6));
        e = bounds.Extent;
        int Nodes(double len) => Math.Max(2, (int)Math.Ceiling((resolution - 1) * len / longest) + 1);
        int nx = Nodes(e.X), ny = Nodes(e.Y), nz = Nodes(e.Z);
        float[] data = new float[nx * ny * nz * 4];
        for (int iz = 0; iz < nz; iz++)
        for (int iy = 0; iy < ny; iy++)
        for (int ix = 0; ix < nx; ix++)
        {
            var p = bounds.Min + Double3.Mul(e, new Double3((double)ix / (nx - 1), (double)iy / (ny - 1), (double)iz / (nz - 1)));
            double n = field.IndexAt(p, out Double3 g);
            int o = ((iz * ny + iy) * nx + ix) * 4;
            data[o] = (float)n; data[o + 1] = (float)g.X; data[o + 2] = (float)g.Y; data[o + 3] = (float)g.Z;
        }
        var grid = new CachedFieldGrid(bounds, nx, ny, nz, data);
        grid.MeasureError(field, errorProbes, seed);
        return grid;
    }

    private void MeasureError<TField>(in TField field, int probes, ulong seed) where TField : struct, IRefractiveIndexField
    {
        double en = 0, eg = 0;
        ulong state = seed;
        for (int i = 0; i < probes; i++)
        {
            var f = new Double3(Hashing.NextUnit(ref state), Hashing.NextUnit(ref state), Hashing.NextUnit(ref state));
            Double3 p = Bounds.Min + Double3.Mul(Bounds.Extent, f);
            double exact = field.IndexAt(p, out Double3 gExact);
            double approx = Sample(p, out Double3 gApprox);
            en = Math.Max(en, Math.Abs(exact - approx));
            eg = Math.Max(eg, (gExact - gApprox).Length());
        }
        MeasuredIndexError = en; MeasuredGradientError = eg; ErrorProbeCount = probes;
    }

    /// <summary>Trilinear n and ∇n at <paramref name="p"/>; (1, 0) outside the grid.</summary>
    public double Sample(Double3 p, out Double3 gradient)
    {
        if (!Bounds.Contains(p)) { gradient = default; return 1; }
        var t = Double3.Mul(p - Bounds.Min, _invSpacing);
        int ix = Math.Min((int)t.X, NX - 2), iy = Math.Min((int)t.Y, NY - 2), iz = Math.Min((int)t.Z, NZ - 2);
        double fx = t.X - ix, fy = t.Y - iy, fz = t.Z - iz;
        double n = 0, gx = 0, gy = 0, gz = 0;
        for (int c = 0; c < 8; c++)
        {
            int dx = c & 1, dy = (c >> 1) & 1, dz = (c >> 2) & 1;
            double w = (dx == 1 ? fx : 1 - fx) * (dy == 1 ? fy : 1 - fy) * (dz == 1 ? fz : 1 - fz);
            int o = (((iz + dz) * NY + iy + dy) * NX + ix + dx) * 4;
            n += w * _data[o]; gx += w * _data[o + 1]; gy += w * _data[o + 2]; gz += w * _data[o + 3];
        }
        gradient = new Double3(gx, gy, gz);
        return n;
    }

    /// <summary>This grid as a transport-ready field.</summary>
    public FieldGridIndex AsField() => new(this);
}

/// <summary>
/// Struct adapter so transport code can be specialised on a <see cref="CachedFieldGrid"/>. Trilinear samples are
/// continuous, so the grid has no index jumps: a jump of the analytic fields is spread over one cell and bends the ray
/// there instead of refracting it (docs/GEOMETRY.md, "Index jumps").
/// </summary>
public readonly struct FieldGridIndex : IIndexJumpField
{
    private readonly CachedFieldGrid _grid;
    public FieldGridIndex(CachedFieldGrid grid) { _grid = grid; }
    public double IndexAt(Double3 p, out Double3 gradient) => _grid.Sample(p, out gradient);

    /// <inheritdoc />
    public bool FirstJumpCrossing(Double3 a, Double3 b, out int surface, out double t) { surface = -1; t = 0; return false; }

    /// <inheritdoc />
    public double JumpLevel(int surface, Double3 p, out Double3 gradient) { gradient = default; return 1; }
}
