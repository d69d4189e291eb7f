using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>The box queries of <see cref="IFieldVolumes"/> over any store of the boxes (one copy for CPU and GPU).</summary>
public static class FieldBoxQueries
{
    public static bool Contains<TBoxes>(in TBoxes boxes, Double3 p) where TBoxes : struct, IValueList<Aabb3>
    {
        int count = boxes.Count;
        for (int i = 0; i < count; i++) if (boxes[i].Contains(p)) return true;
        return false;
    }

    /// <summary>Smallest t ≥ 0 at which x + t·d enters a box (+∞ if none lies ahead).</summary>
    public static double EntryDistance<TBoxes>(in TBoxes boxes, Double3 x, Double3 d) where TBoxes : struct, IValueList<Aabb3>
    {
        double best = double.PositiveInfinity;
        int count = boxes.Count;
        for (int i = 0; i < count; i++)
        {
            Aabb3 b = boxes[i];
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
