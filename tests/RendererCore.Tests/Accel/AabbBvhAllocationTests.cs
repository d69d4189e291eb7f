using System;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel;

public class AabbBvhAllocationTests
{
    private struct Counter : IBvhVisitor
    {
        public long Visits;
        public bool Visit(int itemIndex) { Visits += itemIndex + 1; return true; }
    }

    private static long RunQueries(AabbBvh bvh, Double3[] points, int[] buffer)
    {
        var counter = new Counter();
        long collected = 0;
        Span<int> local = stackalloc int[8];
        for (int i = 0; i + 1 < points.Length; i++)
        {
            bvh.QueryPoint(points[i], ref counter);
            bvh.QuerySegment(points[i], points[i + 1], 0.3, ref counter);
            collected += bvh.CollectPoint(points[i], buffer);
            collected += bvh.CollectSegment(points[i], points[i + 1], 0.1, buffer);
            collected += bvh.CollectPoint(points[i + 1], local);
        }
        return counter.Visits + collected;
    }

    [Fact]
    public void QueryLoopDoesNotAllocate()
    {
        var rng = new Random(3);
        Aabb3[] boxes = BvhTestData.MixedBoxes(rng, 800);
        var bvh = AabbBvh.Build(boxes);
        var points = new Double3[500];
        for (int i = 0; i < points.Length; i++) points[i] = BvhTestData.Point(rng, 12);
        int[] buffer = new int[boxes.Length];

        long warm = 0;
        for (int i = 0; i < 3; i++) warm += RunQueries(bvh, points, buffer); // JIT / tiering warm-up

        long before = GC.GetAllocatedBytesForCurrentThread();
        long work = RunQueries(bvh, points, buffer);
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

        Assert.True(work > 0); // the loop did real work
        Assert.Equal(warm / 3, work);
        Assert.Equal(0, allocated);
    }
}
