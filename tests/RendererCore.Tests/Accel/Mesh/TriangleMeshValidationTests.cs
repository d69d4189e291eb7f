using System;
using System.Linq;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

public class TriangleMeshValidationTests
{
    /// <summary>
    /// Six triangles over seven vertices, one of each kind: valid (0, 5), out-of-range index (1: vertex 9;
    /// 2: vertex −1), NaN vertex (3), zero area (4: repeated vertex). Vertex 6 is NaN.
    /// </summary>
    internal static TriangleMesh MixedBadMesh()
    {
        float nan = float.NaN;
        float[] pos = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 0, 0, 3, 0, 0, nan, 0, 0 };
        int[] idx = { 0, 1, 2, 0, 1, 9, -1, 1, 2, 0, 6, 2, 1, 1, 3, 1, 3, 2 };
        return new TriangleMesh(pos, idx);
    }

    [Fact]
    public void ValidateCountsEveryKindAndNamesTheFirst()
    {
        MeshValidationReport r = MixedBadMesh().Validate();
        Assert.Equal(6, r.TriangleCount);
        Assert.Equal(2, r.ValidCount);
        Assert.Equal(2, r.IndexOutOfRangeCount);
        Assert.Equal(1, r.NonFiniteVertexCount);
        Assert.Equal(1, r.DegenerateCount);
        Assert.Equal(1, r.NonFiniteVertexIndexCount);
        Assert.Equal((1, 3, 4), (r.FirstIndexOutOfRange, r.FirstNonFiniteVertex, r.FirstDegenerate));
        Assert.Equal(4, r.SkippedCount);
        Assert.False(r.IsClean);
    }

    [Fact]
    public void CollinearDistinctVerticesAreDegenerate()
    {
        // (0,0,0), (1,1,1), (2,2,2): exact in float, cross product exactly zero in double.
        var mesh = new TriangleMesh(new float[] { 0, 0, 0, 1, 1, 1, 2, 2, 2 }, new[] { 0, 1, 2 });
        Assert.Equal(TriangleStatus.Degenerate, mesh.Classify(0));
    }

    [Fact]
    public void StructuralMisuseThrowsButBadDataDoesNot()
    {
        Assert.Throws<ArgumentException>(() => new TriangleMesh(new float[4], new int[3]));
        Assert.Throws<ArgumentException>(() => new TriangleMesh(new float[9], new int[4]));
        Assert.Throws<ArgumentException>(() => new TriangleMesh(new float[9], new int[3], normals: new float[3]));
        Assert.Throws<ArgumentException>(() => new TriangleMesh(new float[9], new int[3], uvs: new float[3]));
        var mesh = new TriangleMesh(new float[9], new[] { 5, 6, 7 }, new float[9], new float[6]);
        Assert.True(mesh.HasNormals && mesh.HasUvs);
        Assert.Equal(TriangleStatus.IndexOutOfRange, mesh.Classify(0));
    }

    [Fact]
    public void BvhSkipsBadTrianglesAndHitsOnlyValidOnes()
    {
        TriangleMesh mesh = MixedBadMesh();
        var bvh = TriangleBvh.Build(mesh);
        Assert.Equal(2, bvh.TriangleOrder.Length);
        Assert.Equal(new[] { 0, 5 }, bvh.TriangleOrder.ToArray().Order().ToArray());
        // Straight down through every triangle's area: only the valid ones may answer.
        var rng = new Random(11);
        int hits = 0;
        for (int i = 0; i < 2000; i++)
        {
            var p = new Double3(MeshTestData.Uniform(rng, -0.5, 3.5), MeshTestData.Uniform(rng, -0.5, 1.5), 0);
            bool any = bvh.AnyHit(p + Double3.UnitZ, p - Double3.UnitZ);
            bool closest = bvh.ClosestHit(p + Double3.UnitZ, p - Double3.UnitZ, out MeshHit hit);
            bool brute = MeshTestData.BruteClosest(mesh, p + Double3.UnitZ, p - Double3.UnitZ, out MeshHit bh);
            Assert.Equal(brute, closest);
            Assert.Equal(closest, any);
            if (closest)
            {
                hits++;
                Assert.Contains(hit.Triangle, new[] { 0, 5 });
                Assert.Equal(bh.Triangle, hit.Triangle);
            }
        }
        Assert.InRange(hits, 200, 1800); // both kinds of outcome occurred
    }

    [Fact]
    public void MeshWithoutValidTrianglesGivesAnEmptyBvh()
    {
        var mesh = new TriangleMesh(new float[] { 0, 0, 0, 1, 1, 1, 2, 2, 2 }, new[] { 0, 1, 2, 0, 0, 7 });
        var bvh = TriangleBvh.Build(mesh);
        Assert.Equal(0, bvh.Nodes.Length);
        Assert.False(bvh.AnyHit(new Double3(-1, -1, -1), new Double3(3, 3, 3)));
        Assert.False(bvh.ClosestHit(new Double3(-1, -1, -1), new Double3(3, 3, 3), out _));
        Assert.Equal(0, bvh.CollectCapsule(Double3.Zero, Double3.One, 10, Span<int>.Empty));
    }
}
