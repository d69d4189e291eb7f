using System;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

public class TriangleBvhAllocationTests
{
    private struct Counter : IBvhVisitor
    {
        public long Sum;
        public bool Visit(int itemIndex) { Sum += itemIndex + 1; return true; }
    }

    private static double RunQueries(TriangleBvh bvh, (Double3 A, Double3 B)[] segments, int[] buffer)
    {
        double acc = 0;
        var counter = new Counter();
        foreach ((Double3 a, Double3 b) in segments)
        {
            if (bvh.ClosestHit(a, b, out MeshHit hit)) acc += hit.T + hit.Triangle;
            if (bvh.AnyHit(a, b)) acc += 1;
            acc += bvh.CollectCapsule(a, b, 0.2, buffer);
            bvh.QueryCapsule(a, b, 0.05, ref counter);
        }
        return acc + counter.Sum;
    }

    [Fact]
    public void QueriesDoNotAllocate()
    {
        var rng = new Random(41);
        TriangleMesh mesh = MeshTestData.BumpyGrid(rng, 20);
        var bvh = TriangleBvh.Build(mesh);
        var segments = MeshTestData.Segments(rng, 500, 11);
        int[] buffer = new int[mesh.TriangleCount];
        double warm = 0;
        for (int i = 0; i < 3; i++) warm = RunQueries(bvh, segments, buffer); // JIT and tiering warm-up

        long before = GC.GetAllocatedBytesForCurrentThread();
        double work = RunQueries(bvh, segments, buffer);
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;

        Assert.Equal(warm, work);
        Assert.True(work > 0);
        Assert.Equal(0, allocated);
    }
}
