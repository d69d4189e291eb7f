using System;

namespace XPrimeRay.RendererCore.Common;

/// <summary>Axis-aligned box in world space. <see cref="Empty"/> has Min &gt; Max so that unions start cleanly.</summary>
public readonly struct Aabb3
{
    public readonly Double3 Min, Max;

    public Aabb3(Double3 min, Double3 max) { Min = min; Max = max; }

    public static Aabb3 Empty => new(
        new Double3(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity),
        new Double3(double.NegativeInfinity, double.NegativeInfinity, double.NegativeInfinity));

    /// <summary>An unbounded box, for entities such as infinite planes.</summary>
    public static Aabb3 Infinite => new(
        new Double3(double.NegativeInfinity, double.NegativeInfinity, double.NegativeInfinity),
        new Double3(double.PositiveInfinity, double.PositiveInfinity, double.PositiveInfinity));

    public bool IsEmpty => Min.X > Max.X || Min.Y > Max.Y || Min.Z > Max.Z;
    public Double3 Center => (Min + Max) * 0.5;
    public Double3 Extent => Max - Min;

    public static Aabb3 FromPoints(Double3 a, Double3 b) => new(Double3.Min(a, b), Double3.Max(a, b));
    public static Aabb3 Union(Aabb3 a, Aabb3 b) => new(Double3.Min(a.Min, b.Min), Double3.Max(a.Max, b.Max));
    public Aabb3 Include(Double3 p) => new(Double3.Min(Min, p), Double3.Max(Max, p));
    public Aabb3 Expanded(double r) => new(Min - new Double3(r, r, r), Max + new Double3(r, r, r));

    public bool Contains(Double3 p) =>
        p.X >= Min.X && p.X <= Max.X && p.Y >= Min.Y && p.Y <= Max.Y && p.Z >= Min.Z && p.Z <= Max.Z;

    public bool Overlaps(in Aabb3 o) =>
        Min.X <= o.Max.X && Max.X >= o.Min.X && Min.Y <= o.Max.Y && Max.Y >= o.Min.Y && Min.Z <= o.Max.Z && Max.Z >= o.Min.Z;

    /// <summary>Surface area; used by SAH builders. Infinite boxes return +∞.</summary>
    public double SurfaceArea()
    {
        if (IsEmpty) return 0;
        Double3 e = Extent;
        return 2 * (e.X * e.Y + e.Y * e.Z + e.Z * e.X);
    }

    /// <summary>
    /// Whether the segment a→b, swept by a sphere of radius <paramref name="radius"/>, can touch this box.
    /// Conservative: tests the segment against the box grown by the radius (slab test).
    /// </summary>
    public bool OverlapsSegment(Double3 a, Double3 b, double radius)
    {
        // An empty box's ±∞ bounds would give inverted slabs that the swap below turns into a pass.
        if (IsEmpty) return false;
        Double3 lo = Min - new Double3(radius, radius, radius);
        Double3 hi = Max + new Double3(radius, radius, radius);
        Double3 d = b - a;
        double t0 = 0, t1 = 1;
        for (int axis = 0; axis < 3; axis++)
        {
            double o = a[axis], dir = d[axis], l = lo[axis], h = hi[axis];
            if (Math.Abs(dir) < 1e-300)
            {
                if (o < l || o > h) return false;
                continue;
            }
            double inv = 1.0 / dir;
            double tn = (l - o) * inv, tf = (h - o) * inv;
            if (tn > tf) (tn, tf) = (tf, tn);
            if (tn > t0) t0 = tn;
            if (tf < t1) t1 = tf;
            if (t0 > t1) return false;
        }
        return true;
    }

    public override string ToString() => $"[{Min} .. {Max}]";
}
