using System;
using System.Runtime.Intrinsics.X86;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

/// <summary>
/// The eight-wide tree that <see cref="TriangleBvh.ClosestHit"/> and <see cref="TriangleBvh.AnyHit"/> run on, against
/// the binary tree it was collapsed from and against brute force. Both trees only cull conservatively and break t
/// ties by triangle index, so answers must agree bit for bit (no tolerance).
/// </summary>
public class WideBvhTests
{
    [Theory]
    [InlineData(24, 0)]  // 1,152 triangles: a few wide levels
    [InlineData(96, 1)]  // 18,432 triangles: wide nodes with every fill from 2 to 8 children
    public void TerrainClosestHitsEqualBinaryTreeAndBruteForce(int resolution, int seed)
    {
        var rng = new Random(300 + seed);
        TriangleMesh mesh = ProceduralMeshes.Terrain(resolution);
        var bvh = TriangleBvh.Build(mesh);
        Assert.NotNull(bvh.Wide);
        Aabb3 box = bvh.Bounds;
        int hits = 0, checkedBrute = 0;
        for (int i = 0; i < 4000; i++)
        {
            // Half the segments come from above the terrain toward random points on its box (mostly hits), half
            // cross the whole box at random (hits, misses, grazing entries).
            Double3 a = i % 2 == 0
                ? new Double3(MeshTestData.Uniform(rng, -1.5, 1.5), box.Max.Y + 0.5, MeshTestData.Uniform(rng, -1.5, 1.5))
                : RandomPointNear(rng, box);
            Double3 b = RandomPointNear(rng, box);
            bool wide = bvh.ClosestHit(a, b, out MeshHit w);
            bool binary = bvh.ClosestHitBinary(a, b, out MeshHit h);
            Assert.Equal(binary, wide);
            Assert.Equal(binary, bvh.AnyHit(a, b));
            Assert.Equal(binary, bvh.AnyHitBinary(a, b));
            if (i % 10 == 0)
            {
                // Brute force is slow on the larger mesh: every tenth segment.
                Assert.Equal(MeshTestData.BruteClosest(mesh, a, b, out MeshHit brute), wide);
                if (wide) AssertSame(brute, w);
                checkedBrute++;
            }
            if (!wide) continue;
            hits++;
            AssertSame(h, w);
            // The corners a hit reads from its leaf slot are the mesh's own (exactly: the leaf holds copies of the floats).
            Assert.True(mesh.TryGetTriangle(w.Triangle, out Double3 m0, out Double3 m1, out Double3 m2));
            Assert.True(bvh.Corners(w, out Double3 c0, out Double3 c1, out Double3 c2));
            Assert.True(m0 == c0 && m1 == c1 && m2 == c2, $"segment {i}: slot corners differ from triangle {w.Triangle}'s");
        }
        Assert.True(hits > 1000 && hits < 3900, $"{hits} hits of 4000"); // both outcomes well represented
        Assert.True(checkedBrute == 400);
    }

    [Fact]
    public void SingleLeafMeshUsesAOneChildRoot()
    {
        TriangleMesh mesh = ProceduralMeshes.Grid(1, 1); // 2 triangles: the binary root is a leaf
        var bvh = TriangleBvh.Build(mesh);
        Assert.Equal(1, bvh.Nodes.Length);
        Assert.Equal(1, bvh.Wide!.NodeCount);
        var rng = new Random(5);
        int hits = 0;
        foreach ((Double3 a, Double3 b) in MeshTestData.Segments(rng, 2000, 1.5))
        {
            bool found = bvh.ClosestHit(a, b, out MeshHit w);
            Assert.Equal(MeshTestData.BruteClosest(mesh, a, b, out MeshHit brute), found);
            Assert.Equal(found, bvh.AnyHit(a, b));
            if (!found) continue;
            AssertSame(brute, w);
            hits++;
        }
        Assert.True(hits > 20, $"{hits} hits");
    }

    /// <summary>
    /// Every lane of every slab-test path (scalar, AVX, AVX-512 where the CPU has them) against the binary tree's
    /// <see cref="SlabTest"/> on the same box: the same hit bit, and the same entry t where hit.
    /// </summary>
    [Fact]
    public void SlabTestPathsAgreeWithTheBinarySlabTestLaneByLane()
    {
        var rng = new Random(77);
        float[] node = new float[WideBvh.NodeFloats];
        var boxes = new BlasNode[WideBvh.Width];
        double[] tScalar = new double[WideBvh.Width];
        double[] tVector = new double[WideBvh.Width];
        int hits = 0, lanes = 0;
        for (int round = 0; round < 3000; round++)
        {
            for (int i = 0; i < WideBvh.Width; i++)
            {
                bool empty = i >= 2 + round % 7; // 2..8 live children, the rest empty as the collapse writes them
                float x = (float)MeshTestData.Uniform(rng, -3, 3), y = (float)MeshTestData.Uniform(rng, -3, 3), z = (float)MeshTestData.Uniform(rng, -3, 3);
                float ex = (float)MeshTestData.Uniform(rng, 0, 2), ey = round % 5 == 0 ? 0 : (float)MeshTestData.Uniform(rng, 0, 2), ez = (float)MeshTestData.Uniform(rng, 0, 2);
                boxes[i] = new BlasNode(x, y, z, x + ex, y + ey, z + ez, 0, 1);
                float[] v = empty
                    ? [float.PositiveInfinity, float.PositiveInfinity, float.PositiveInfinity, float.NegativeInfinity, float.NegativeInfinity, float.NegativeInfinity]
                    : [x, y, z, x + ex, y + ey, z + ez];
                for (int r = 0; r < 6; r++) node[WideBvh.Width * r + i] = v[r];
            }
            // Aim through a random live box's centre half the time, so many lanes hit (and others graze or miss).
            Double3 a = MeshTestData.Point(rng, 4), b = MeshTestData.Point(rng, 4);
            if (round % 2 == 0) b = a + (boxes[rng.Next(2 + round % 7)].Bounds.Center - a) * 2;
            if (round % 4 == 0) b = new Double3(a.X, b.Y, b.Z); // a zero direction component
            double tMax = round % 3 == 0 ? 1.0 : rng.NextDouble();
            double scale = 3;
            var wide = new WideSlabTest(a, b, scale);
            var binary = new SlabTest(a, b, scale);
            uint scalar = wide.Hit8Scalar(ref node[0], tMax, ref tScalar[0]);
            for (int i = 0; i < WideBvh.Width; i++)
            {
                bool live = i < 2 + round % 7;
                bool expected = live && binary.Hit(ref boxes[i], tMax, out double tn);
                Assert.Equal(expected, (scalar >> i & 1) == 1);
                if (expected) { Assert.Equal(BinaryEntry(binary, boxes[i], tMax), tScalar[i]); hits++; }
                lanes++;
            }
            if (Avx.IsSupported)
            {
                Assert.Equal(scalar, wide.Hit8Avx(ref node[0], tMax, ref tVector[0]));
                AssertHitLanesEqual(scalar, tScalar, tVector);
            }
            if (Avx512F.IsSupported)
            {
                Assert.Equal(scalar, wide.Hit8Avx512(ref node[0], tMax, ref tVector[0]));
                AssertHitLanesEqual(scalar, tScalar, tVector);
            }
        }
        Assert.True(hits > 500 && hits < lanes / 2, $"{hits} of {lanes} lanes hit"); // ~830 of 24,000: both outcomes well represented
    }

    private static double BinaryEntry(SlabTest binary, BlasNode box, double tMax)
    {
        binary.Hit(ref box, tMax, out double tn);
        return tn;
    }

    private static void AssertHitLanesEqual(uint mask, double[] expected, double[] actual)
    {
        for (int i = 0; i < WideBvh.Width; i++)
            if ((mask >> i & 1) == 1) Assert.Equal(expected[i], actual[i]);
    }

    private static Double3 RandomPointNear(Random rng, Aabb3 box) => new(
        MeshTestData.Uniform(rng, box.Min.X - 0.2, box.Max.X + 0.2),
        MeshTestData.Uniform(rng, box.Min.Y - 0.2, box.Max.Y + 0.2),
        MeshTestData.Uniform(rng, box.Min.Z - 0.2, box.Max.Z + 0.2));

    private static void AssertSame(MeshHit expected, MeshHit actual)
    {
        Assert.Equal(expected.Triangle, actual.Triangle);
        Assert.Equal(expected.T, actual.T);
        Assert.Equal(expected.U, actual.U);
        Assert.Equal(expected.V, actual.V);
    }
}
