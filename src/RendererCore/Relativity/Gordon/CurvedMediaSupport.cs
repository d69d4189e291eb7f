using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Where the media of a curved-spacetime scene may differ from vacuum, in scene coordinates: one box per enabled
/// field with its path, and their union. Outside every box <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/> is
/// the background metric exactly, and <see cref="CurvedGordonValidation"/> certifies the medium's 4-velocity over
/// exactly these boxes, so the metric never needs u where it was not checked.
/// </summary>
public readonly struct CurvedMediaSupport
{
    private readonly Aabb3[] _boxes;
    private readonly string[] _paths;
    private readonly FieldVolumes _volumes;

    /// <summary>The smallest box holding every medium box (empty without media).</summary>
    public readonly Aabb3 Union;

    /// <param name="boxes">Scene-space boxes outside which n ≡ 1 exactly.</param>
    /// <param name="paths">The field each box belongs to (named in refusals); same length as <paramref name="boxes"/>.</param>
    /// <exception cref="ArgumentException">The two arrays differ in length.</exception>
    public CurvedMediaSupport(Aabb3[] boxes, string[] paths)
    {
        ArgumentNullException.ThrowIfNull(boxes);
        ArgumentNullException.ThrowIfNull(paths);
        if (boxes.Length != paths.Length) throw new ArgumentException($"{boxes.Length} boxes but {paths.Length} paths", nameof(paths));
        _boxes = boxes; _paths = paths;
        _volumes = new FieldVolumes(boxes, CurvatureBoundGrid.Empty);
        Aabb3 union = Aabb3.Empty;
        foreach (Aabb3 b in boxes) union = Aabb3.Union(union, b);
        Union = union;
    }

    /// <summary>A medium that may be anywhere (one infinite box): n is evaluated at every point.</summary>
    public static CurvedMediaSupport Everywhere(string path = "medium") => new([Aabb3.Infinite], [path]);

    /// <summary>
    /// The enabled fields' support boxes (<see cref="FieldEntitySOA.WorldBounds"/>). With a cached
    /// <see cref="CachedFieldGrid"/> each box grows by one grid cell per axis (clipped to the grid), because the
    /// trilinear n of a cell that touches a box differs from 1 up to one cell outside it.
    /// </summary>
    public static CurvedMediaSupport Of(SceneSnapshot snapshot)
    {
        FieldEntitySOA f = snapshot.Fields;
        int count = 0;
        for (int i = 0; i < f.Count; i++) if ((f.Flags[i] & FieldFlags.Disabled) == 0) count++;
        var boxes = new Aabb3[count];
        string[] paths = new string[count];
        CachedFieldGrid? grid = snapshot.FieldGrid;
        for (int i = 0, j = 0; i < f.Count; i++)
        {
            if ((f.Flags[i] & FieldFlags.Disabled) != 0) continue;
            boxes[j] = grid is null ? f.WorldBounds[i] : GrownByOneCell(f.WorldBounds[i], grid);
            paths[j++] = f.Paths[i];
        }
        return new CurvedMediaSupport(boxes, paths);
    }

    public int Count => _boxes?.Length ?? 0;
    public ReadOnlySpan<Aabb3> Boxes => _boxes;
    public ReadOnlySpan<string> Paths => _paths;

    /// <summary>True inside some medium box (the union box is tested first, so points far from media cost six compares).</summary>
    public bool Contains(Double3 p) => Contains(Union, new ArrayValues<Aabb3>(_boxes), p);

    /// <summary>The one membership rule over any store of the boxes (CPU arrays or device buffers).</summary>
    public static bool Contains<TBoxes>(Aabb3 union, TBoxes boxes, Double3 p) where TBoxes : struct, IValueList<Aabb3> =>
        union.Contains(p) && (boxes.Count == 1 || FieldBoxQueries.Contains(in boxes, p));

    /// <summary>Smallest t ≥ 0 at which p + t·d (unit d) enters a medium box; +∞ if none lies ahead.</summary>
    public double EntryDistance(Double3 p, Double3 d) => _volumes.EntryDistance(p, d);

    private static Aabb3 GrownByOneCell(Aabb3 box, CachedFieldGrid grid)
    {
        Double3 e = grid.Bounds.Extent;
        var cell = new Double3(e.X / (grid.NX - 1), e.Y / (grid.NY - 1), e.Z / (grid.NZ - 1));
        // A hair more than one cell, so a point on the grown face is still in the grown box despite rounding.
        Double3 pad = cell * (1 + 1e-9);
        return new Aabb3(Double3.Max(box.Min - pad, grid.Bounds.Min), Double3.Min(box.Max + pad, grid.Bounds.Max));
    }
}
