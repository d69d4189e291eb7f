using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Where rays can bend: the enabled fields' support boxes and the curvature bound inside them. Outside
/// every box n ≡ 1, so transport flies straight to the next box or out of the scene in one exact segment.
/// </summary>
public readonly struct FieldVolumes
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

    public bool Contains(Double3 p)
    {
        foreach (ref readonly Aabb3 b in _boxes.AsSpan()) if (b.Contains(p)) return true;
        return false;
    }

    /// <summary>Smallest t ≥ 0 at which x + t·d enters a box (+∞ if none lies ahead).</summary>
    public double EntryDistance(Double3 x, Double3 d)
    {
        double best = double.PositiveInfinity;
        foreach (ref readonly Aabb3 b in _boxes.AsSpan())
        {
            double t0 = 0, t1 = double.PositiveInfinity;
            bool hit = true;
            for (int axis = 0; axis < 3 && hit; axis++)
            {
                double o = x[axis], dir = d[axis], lo = b.Min[axis], hi = b.Max[axis];
                if (Math.Abs(dir) < 1e-300) { hit = o >= lo && o <= hi; continue; }
                double inv = 1 / dir, tn = (lo - o) * inv, tf = (hi - o) * inv;
                if (tn > tf) (tn, tf) = (tf, tn);
                t0 = Math.Max(t0, tn); t1 = Math.Min(t1, tf);
                hit = t0 <= t1;
            }
            if (hit && t0 < best) best = t0;
        }
        return best;
    }
}
