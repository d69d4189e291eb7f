using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Where rays can bend: the enabled fields' support boxes and the curvature bound inside them. Outside
/// every box n ≡ 1, so transport flies straight to the next box or out of the scene in one exact segment.
/// </summary>
public readonly struct FieldVolumes : IFieldVolumes
{
    private readonly Aabb3[] _boxes;
    public readonly CurvatureBoundGrid Curvature;

    public FieldVolumes(Aabb3[] boxes, CurvatureBoundGrid curvature) { _boxes = boxes; Curvature = curvature; }

    /// <summary>Volumes of a snapshot's enabled fields.</summary>
    public static FieldVolumes Of(SceneSnapshot snapshot)
    {
        var f = snapshot.Fields;
        int n = 0;
        for (int i = 0; i < f.Count; i++) if ((f.Flags[i] & FieldFlags.Disabled) == 0) n++;
        var boxes = new Aabb3[n];
        for (int i = 0, j = 0; i < f.Count; i++) if ((f.Flags[i] & FieldFlags.Disabled) == 0) boxes[j++] = f.WorldBounds[i];
        return new FieldVolumes(boxes, snapshot.CurvatureGrid);
    }

    /// <summary>The enabled fields' boxes (what a GPU backend uploads).</summary>
    public System.ReadOnlySpan<Aabb3> Boxes => _boxes;

    public bool Contains(Double3 p) => FieldBoxQueries.Contains(new ArrayValues<Aabb3>(_boxes), p);

    /// <summary>Smallest t ≥ 0 at which x + t·d enters a box (+∞ if none lies ahead).</summary>
    public double EntryDistance(Double3 x, Double3 d) => FieldBoxQueries.EntryDistance(new ArrayValues<Aabb3>(_boxes), x, d);

    public double MaxCurvatureIn(in Aabb3 region) => Curvature.MaxCurvatureIn(in region);
}
