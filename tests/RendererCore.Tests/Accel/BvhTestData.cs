using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Tests.Accel;

/// <summary>Seeded random scenes and brute-force oracles shared by the BVH tests.</summary>
internal static class BvhTestData
{
    public static double Uniform(Random rng, double lo, double hi) => lo + (hi - lo) * rng.NextDouble();

    public static Double3 Point(Random rng, double halfWidth) =>
        new(Uniform(rng, -halfWidth, halfWidth), Uniform(rng, -halfWidth, halfWidth), Uniform(rng, -halfWidth, halfWidth));

    /// <summary>
    /// A mix of ordinary, zero-extent (points and flat boxes), duplicated, slab (one infinite axis),
    /// fully infinite and empty boxes, so every class the BVH distinguishes occurs.
    /// </summary>
    public static Aabb3[] MixedBoxes(Random rng, int count)
    {
        var boxes = new Aabb3[count];
        for (int i = 0; i < count; i++)
        {
            int kind = rng.Next(20);
            Double3 c = Point(rng, 10);
            var e = new Double3(Uniform(rng, 0, 3), Uniform(rng, 0, 3), Uniform(rng, 0, 3));
            boxes[i] = kind switch
            {
                0 => new Aabb3(c, c), // a point
                1 => new Aabb3(c - new Double3(e.X, 0, e.Z), c + new Double3(e.X, 0, e.Z)), // flat
                2 => Aabb3.Infinite,
                3 => new Aabb3(new Double3(double.NegativeInfinity, c.Y - e.Y, double.NegativeInfinity),
                               new Double3(double.PositiveInfinity, c.Y + e.Y, double.PositiveInfinity)), // slab
                4 => Aabb3.Empty,
                5 when i > 0 => boxes[rng.Next(i)], // duplicate
                _ => new Aabb3(c - e, c + e),
            };
        }
        return boxes;
    }

    /// <summary>Query points: random ones plus box corners and centres, so boundaries are exercised.</summary>
    public static Double3 QueryPoint(Random rng, Aabb3[] boxes)
    {
        int pick = rng.Next(3);
        if (pick == 0 || boxes.Length == 0) return Point(rng, 12);
        Aabb3 b = boxes[rng.Next(boxes.Length)];
        if (!b.Min.IsFinite() || !b.Max.IsFinite()) return Point(rng, 12);
        return pick == 1 ? b.Min : b.Max;
    }

    public static List<int> BruteForcePoint(Aabb3[] boxes, Double3 p)
    {
        var r = new List<int>();
        for (int i = 0; i < boxes.Length; i++)
        {
            Aabb3 b = AabbBvh.Sanitize(boxes[i]);
            if (!b.IsEmpty && b.Contains(p)) r.Add(i);
        }
        return r;
    }

    public static List<int> BruteForceSegment(Aabb3[] boxes, Double3 a, Double3 b, double radius)
    {
        var r = new List<int>();
        for (int i = 0; i < boxes.Length; i++)
        {
            Aabb3 box = AabbBvh.Sanitize(boxes[i]);
            if (!box.IsEmpty && box.OverlapsSegment(a, b, radius)) r.Add(i);
        }
        return r;
    }

    /// <summary>Records every visit; a struct visitor holding a list is fine in tests (no hot path).</summary>
    public struct Recorder : IBvhVisitor
    {
        public List<int> Items;
        public int StopAfter; // 0 = never stop

        public bool Visit(int itemIndex)
        {
            Items.Add(itemIndex);
            return StopAfter == 0 || Items.Count < StopAfter;
        }
    }

    public static Recorder NewRecorder(int stopAfter = 0) => new() { Items = new List<int>(), StopAfter = stopAfter };
}
