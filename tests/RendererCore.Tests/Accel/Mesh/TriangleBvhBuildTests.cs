using System;
using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

public class TriangleBvhBuildTests
{
    private static void AssertSameTree(TriangleBvh x, TriangleBvh y)
    {
        Assert.True(MemoryMarshal.AsBytes(x.Nodes).SequenceEqual(MemoryMarshal.AsBytes(y.Nodes)), "node arrays differ");
        Assert.True(x.TriangleOrder.SequenceEqual(y.TriangleOrder), "triangle order differs");
        Assert.Equal(x.Depth, y.Depth);
    }

    [Fact]
    public void BuildIsIdenticalForAnyDegreeOfParallelism()
    {
        // A low threshold forces hundreds of parallel subtree tasks; the trees must still be byte-identical.
        var rng = new Random(31);
        TriangleMesh mesh = MeshTestData.BumpyGrid(rng, 70); // 9800 triangles
        var sequential = TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 1 });
        for (int run = 0; run < 3; run++)
        {
            AssertSameTree(sequential, TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { ParallelThreshold = 32 }));
            AssertSameTree(sequential, TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 3, ParallelThreshold = 100 }));
        }
        AssertSameTree(sequential, TriangleBvh.Build(mesh));
    }

    [Fact]
    public void TreeInvariantsHold()
    {
        var rng = new Random(32);
        TriangleMesh mesh = MeshTestData.RandomTriangles(rng, 5000, 10);
        var bvh = TriangleBvh.Build(mesh);
        ReadOnlySpan<BlasNode> nodes = bvh.Nodes;
        bool[] seen = new bool[mesh.TriangleCount];
        int leaves = 0;
        for (int i = 0; i < nodes.Length; i++)
        {
            BlasNode n = nodes[i];
            if (n.IsLeaf)
            {
                leaves++;
                Assert.InRange(n.Count, 1, TriangleBvh.MaxLeafSize);
                for (int s = n.LeftOrFirst; s < n.LeftOrFirst + n.Count; s++)
                {
                    int t = bvh.TriangleOrder[s];
                    Assert.False(seen[t]);
                    seen[t] = true;
                    mesh.TryGetTriangle(t, out Double3 v0, out Double3 v1, out Double3 v2);
                    Assert.True(n.Bounds.Contains(v0) && n.Bounds.Contains(v1) && n.Bounds.Contains(v2));
                }
            }
            else
            {
                Assert.True(n.LeftOrFirst > i && n.LeftOrFirst + 1 < nodes.Length);
                foreach (BlasNode c in new[] { nodes[n.LeftOrFirst], nodes[n.LeftOrFirst + 1] })
                    Assert.True(n.Bounds.Contains(c.Bounds.Min) && n.Bounds.Contains(c.Bounds.Max));
            }
        }
        Assert.All(seen, Assert.True); // every valid triangle in exactly one leaf
        Assert.Equal(2 * leaves - 1, nodes.Length);
        Assert.InRange(bvh.Depth, 1, TriangleBvh.MaxDepth);
    }

    [Fact]
    public void IdenticalTrianglesStillBuildWithinTheDepthBound()
    {
        // 3000 copies of one triangle: no SAH split exists; the median fallback must terminate and bound depth.
        float[] pos = new float[] { 0, 0, 0, 1, 0, 0, 0, 1, 0 };
        int[] idx = new int[3 * 3000];
        for (int i = 0; i < idx.Length; i++) idx[i] = i % 3;
        var mesh = new TriangleMesh(pos, idx);
        var bvh = TriangleBvh.Build(mesh);
        Assert.InRange(bvh.Depth, 1, TriangleBvh.MaxDepth);
        Assert.True(bvh.ClosestHit(new Double3(0.2, 0.2, 1), new Double3(0.2, 0.2, -1), out MeshHit hit));
        Assert.Equal(0, hit.Triangle); // ties at equal t go to the lowest index
    }

    [Fact]
    public void ExponentiallySpacedTrianglesRespectTheDepthBound()
    {
        // Sizes and gaps growing geometrically make SAH peel one triangle per level; the guard must cap the depth.
        int count = 200;
        float[] pos = new float[9 * count];
        int[] idx = new int[3 * count];
        for (int t = 0; t < count; t++)
        {
            float x = MathF.Pow(1.15f, t);
            float[] c = { x, 0, 0, x * 1.05f, 0, 0, x, x * 0.05f, 0 };
            Array.Copy(c, 0, pos, 9 * t, 9);
            for (int k = 0; k < 3; k++) idx[3 * t + k] = 3 * t + k;
        }
        var bvh = TriangleBvh.Build(new TriangleMesh(pos, idx));
        Assert.InRange(bvh.Depth, 1, TriangleBvh.MaxDepth);
    }
}
