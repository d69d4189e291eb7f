using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel;

/// <summary>
/// Queries against a brute-force loop over the same predicate. Exact set equality is required: the BVH
/// applies the identical predicate to each item, so there is no tolerance to allow.
/// </summary>
public class AabbBvhQueryTests
{
    public static IEnumerable<object[]> Sizes() =>
        new[] { 0, 1, 3, 4, 5, 17, 100, 600 }.Select(n => new object[] { n });

    [Theory]
    [MemberData(nameof(Sizes))]
    public void PointQueryEqualsBruteForce(int count)
    {
        var rng = new Random(1000 + count);
        Aabb3[] boxes = BvhTestData.MixedBoxes(rng, count);
        var bvh = AabbBvh.Build(boxes);
        int[] buffer = new int[count + 1];
        int nonEmptyResults = 0;
        for (int q = 0; q < 200; q++)
        {
            Double3 p = BvhTestData.QueryPoint(rng, boxes);
            List<int> expected = BvhTestData.BruteForcePoint(boxes, p);

            int n = bvh.CollectPoint(p, buffer);
            Assert.Equal(expected, buffer.Take(n).OrderBy(i => i));

            var rec = BvhTestData.NewRecorder();
            Assert.True(bvh.QueryPoint(p, ref rec));
            Assert.Equal(expected, rec.Items.OrderBy(i => i));
            if (expected.Count > 0) nonEmptyResults++;
        }
        // Guard against a vacuous pass: most queries of a populated scene must find something.
        if (count >= 17) Assert.True(nonEmptyResults > 100, $"only {nonEmptyResults} non-empty results");
    }

    [Theory]
    [MemberData(nameof(Sizes))]
    public void SegmentQueryEqualsBruteForce(int count)
    {
        var rng = new Random(2000 + count);
        Aabb3[] boxes = BvhTestData.MixedBoxes(rng, count);
        var bvh = AabbBvh.Build(boxes);
        int[] buffer = new int[count + 1];
        for (int q = 0; q < 200; q++)
        {
            Double3 a = BvhTestData.QueryPoint(rng, boxes);
            int kind = rng.Next(4);
            Double3 b = kind switch
            {
                0 => a, // zero-length segment
                1 => a + new Double3(BvhTestData.Uniform(rng, -20, 20), 0, 0), // axis-parallel
                _ => BvhTestData.Point(rng, 14),
            };
            double radius = rng.Next(3) == 0 ? 0 : BvhTestData.Uniform(rng, 0, 1.5);
            List<int> expected = BvhTestData.BruteForceSegment(boxes, a, b, radius);

            int n = bvh.CollectSegment(a, b, radius, buffer);
            Assert.Equal(expected, buffer.Take(n).OrderBy(i => i));

            var rec = BvhTestData.NewRecorder();
            Assert.True(bvh.QuerySegment(a, b, radius, ref rec));
            Assert.Equal(expected, rec.Items.OrderBy(i => i));
        }
    }

    public static IEnumerable<object[]> SingleBoxes() => new[]
    {
        new Aabb3(new Double3(-1, -2, -0.5), new Double3(2, 1, 0.5)), // bounded: the root's box
        new Aabb3(new Double3(-1, -1, -1), new Double3(-1, 1, 1)), // zero extent on one axis, still in the tree
        Aabb3.Infinite, // unbounded: kept in the unbounded list
        new Aabb3(new Double3(double.NegativeInfinity, -1, -1), new Double3(1, 1, 1)), // half-unbounded
        new Aabb3(new Double3(double.NaN, -1, -1), new Double3(1, 1, 1)), // widened to −∞ on that side
        Aabb3.Empty, // never reported
    }.Select(b => new object[] { b.Min.X, b.Min.Y, b.Min.Z, b.Max.X, b.Max.Y, b.Max.Z });

    /// <summary>A one-item tree answers a segment query with its box's test alone; the walk and brute force are the oracle.</summary>
    [Theory]
    [MemberData(nameof(SingleBoxes))]
    public void OneItemSegmentQueryEqualsTheWalkAndBruteForce(double x0, double y0, double z0, double x1, double y1, double z1)
    {
        Aabb3[] boxes = [new Aabb3(new Double3(x0, y0, z0), new Double3(x1, y1, z1))];
        var bvh = AabbBvh.Build(boxes);
        var rng = new Random(31);
        int[] buffer = new int[1];
        int found = 0;
        for (int q = 0; q < 200; q++)
        {
            Double3 a = BvhTestData.Point(rng, 4), b = q % 5 == 0 ? a : BvhTestData.Point(rng, 4);
            double radius = q % 3 == 0 ? 0 : BvhTestData.Uniform(rng, 0, 1);
            List<int> expected = BvhTestData.BruteForceSegment(boxes, a, b, radius);
            var rec = BvhTestData.NewRecorder();
            bvh.QuerySegment(a, b, radius, ref rec);
            int n = bvh.CollectSegment(a, b, radius, buffer);
            Assert.Equal(expected, rec.Items);
            Assert.Equal(expected, buffer.Take(n));
            Assert.Equal(n, bvh.CollectSegment(a, b, radius, Span<int>.Empty));
            found += n;
        }
        // Not vacuous: every box but the empty one (never reported) is met by some of the segments.
        if (!boxes[0].IsEmpty) Assert.True(found > 0, "no segment met the box");
    }

    [Fact]
    public void NaNBoundsAreWidenedSoTheItemIsNeverMissed()
    {
        double nan = double.NaN;
        Aabb3[] boxes =
        {
            new(new Double3(nan, nan, nan), new Double3(nan, nan, nan)),      // e.g. a transformed infinite box
            new(new Double3(nan, 0, 0), new Double3(1, 1, 1)),                // x ∈ (−∞, 1]
            new(new Double3(5, 5, 5), new Double3(6, 6, 6)),
        };
        var bvh = AabbBvh.Build(boxes);
        Span<int> buf = stackalloc int[4];
        int n = bvh.CollectPoint(new Double3(-1e6, 0.5, 0.5), buf);
        Assert.Equal(new[] { 0, 1 }, buf[..n].ToArray().OrderBy(i => i));
        n = bvh.CollectPoint(new Double3(5.5, 5.5, 5.5), buf);
        Assert.Equal(new[] { 0, 2 }, buf[..n].ToArray().OrderBy(i => i));
    }

    [Fact]
    public void VisitingOrderIsDeterministicWithUnboundedItemsFirst()
    {
        var rng = new Random(7);
        Aabb3[] boxes = BvhTestData.MixedBoxes(rng, 300);
        AabbBvh first = AabbBvh.Build(boxes), second = AabbBvh.Build(boxes.ToArray());
        var unbounded = new HashSet<int>(first.UnboundedItems.ToArray());
        Assert.NotEmpty(unbounded);
        for (int q = 0; q < 50; q++)
        {
            Double3 a = BvhTestData.Point(rng, 12), b = BvhTestData.Point(rng, 12);
            var r1 = BvhTestData.NewRecorder();
            var r2 = BvhTestData.NewRecorder();
            first.QuerySegment(a, b, 0.2, ref r1);
            second.QuerySegment(a, b, 0.2, ref r2);
            Assert.Equal(r1.Items, r2.Items);

            int leading = r1.Items.TakeWhile(unbounded.Contains).Count();
            Assert.Equal(r1.Items.Count(unbounded.Contains), leading);
            Assert.Equal(r1.Items.Take(leading).OrderBy(i => i), r1.Items.Take(leading)); // ascending
        }
    }

    [Fact]
    public void VisitorCanStopEarly()
    {
        var rng = new Random(11);
        Aabb3[] boxes = Enumerable.Range(0, 200).Select(_ => new Aabb3(BvhTestData.Point(rng, 1) - Double3.One, BvhTestData.Point(rng, 1) + Double3.One)).ToArray();
        var bvh = AabbBvh.Build(boxes);
        Double3 p = Double3.Zero;
        int total = BvhTestData.BruteForcePoint(boxes, p).Count;
        Assert.True(total > 10);

        var stopping = BvhTestData.NewRecorder(stopAfter: 3);
        Assert.False(bvh.QueryPoint(p, ref stopping));
        Assert.Equal(3, stopping.Items.Count);

        var full = BvhTestData.NewRecorder();
        Assert.True(bvh.QueryPoint(p, ref full));
        Assert.Equal(full.Items.Take(3), stopping.Items); // early stop is a prefix of the full order
    }

    [Fact]
    public void CollectReportsTotalCountWhenOutputIsTooSmall()
    {
        var rng = new Random(13);
        Aabb3[] boxes = BvhTestData.MixedBoxes(rng, 400);
        var bvh = AabbBvh.Build(boxes);
        Double3 a = new(-12, 0, 0), b = new(12, 0, 0);
        var full = BvhTestData.NewRecorder();
        bvh.QuerySegment(a, b, 1.0, ref full);
        Assert.True(full.Items.Count > 8);

        int[] small = new int[5];
        int n = bvh.CollectSegment(a, b, 1.0, small);
        Assert.Equal(full.Items.Count, n);                 // n > small.Length flags truncation
        Assert.Equal(full.Items.Take(5), small);          // the written part is the visiting-order prefix
        Assert.Equal(full.Items.Count, bvh.CollectSegment(a, b, 1.0, Span<int>.Empty));
    }
}
