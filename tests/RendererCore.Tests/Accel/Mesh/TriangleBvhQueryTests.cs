using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

/// <summary>
/// The BLAS against brute force over every triangle with the same watertight test. The BVH only culls
/// (conservatively padded boxes) and breaks t ties by triangle index like the oracle, so closest hits must
/// agree bit for bit: same triangle, same t, same barycentrics — no tolerance.
/// </summary>
public class TriangleBvhQueryTests
{
    public static IEnumerable<object[]> Meshes()
    {
        yield return new object[] { "random", 0 };
        yield return new object[] { "sphere", 1 };
        yield return new object[] { "grid", 2 };
        yield return new object[] { "cube", 3 };
    }

    private static (TriangleMesh Mesh, double HalfWidth, double ZScale) MakeMesh(string kind, Random rng) => kind switch
    {
        "random" => (MeshTestData.RandomTriangles(rng, 1500, 4), 5, 1),
        "sphere" => (ProceduralMeshes.UvSphere(24, 48, 2f), 3, 1),
        "grid" => (MeshTestData.BumpyGrid(rng, 30), 17, 0.1), // heights within ±0.5: keep segments near the sheet
        _ => (ProceduralMeshes.Cube(8, 1.5f), 2.5, 1),
    };

    [Theory]
    [MemberData(nameof(Meshes))]
    public void ClosestAndAnyHitMatchBruteForce(string kind, int seed)
    {
        var rng = new Random(100 + seed);
        (TriangleMesh mesh, double w, double zScale) = MakeMesh(kind, rng);
        var bvh = TriangleBvh.Build(mesh);
        int hits = 0, misses = 0;
        foreach ((Double3 a, Double3 b) in MeshTestData.Segments(rng, 1500, w, zScale))
        {
            bool brute = MeshTestData.BruteClosest(mesh, a, b, out MeshHit expected);
            bool found = bvh.ClosestHit(a, b, out MeshHit hit);
            Assert.Equal(brute, found);
            Assert.Equal(found, bvh.AnyHit(a, b));
            if (!found) { misses++; continue; }
            hits++;
            Assert.Equal(expected.Triangle, hit.Triangle);
            Assert.Equal(expected.T, hit.T);
            Assert.Equal(expected.U, hit.U);
            Assert.Equal(expected.V, hit.V);
        }
        // Both outcomes are well represented, so neither branch is vacuous.
        Assert.True(hits > 150 && misses > 150, $"{kind}: {hits} hits, {misses} misses");
    }

    [Fact]
    public void HitPointLiesOnSegmentAndTriangle()
    {
        var rng = new Random(7);
        TriangleMesh mesh = MeshTestData.RandomTriangles(rng, 800, 4);
        var bvh = TriangleBvh.Build(mesh);
        int checkedHits = 0;
        foreach ((Double3 a, Double3 b) in MeshTestData.Segments(rng, 2000, 5))
        {
            if (!bvh.ClosestHit(a, b, out MeshHit hit)) continue;
            checkedHits++;
            Assert.InRange(hit.T, 0, 1);
            Assert.True(hit.U >= 0 && hit.V >= 0 && hit.U + hit.V <= 1 + 1e-12);
            mesh.TryGetTriangle(hit.Triangle, out Double3 v0, out Double3 v1, out Double3 v2);
            Double3 onTriangle = v0 * (1 - hit.U - hit.V) + v1 * hit.U + v2 * hit.V;
            // Coordinates ≤ ~10 and segments ≤ ~16 long: 1e-9 absolute is ~10⁶ ulps, room for the
            // ill-conditioning of steep-angle hits, yet 10⁷ times smaller than a triangle.
            Assert.True(Double3.Distance(hit.PointOn(a, b), onTriangle) < 1e-9, $"{hit.PointOn(a, b)} vs {onTriangle}");
        }
        Assert.True(checkedHits > 100);
    }

    [Theory]
    [InlineData(0.0)]
    [InlineData(0.05)]
    [InlineData(0.7)]
    public void CapsuleCandidatesMatchBruteForce(double radius)
    {
        var rng = new Random(21);
        TriangleMesh mesh = MeshTestData.BumpyGrid(rng, 24);
        var bvh = TriangleBvh.Build(mesh);
        int[] buffer = new int[mesh.TriangleCount];
        int nonEmpty = 0;
        foreach ((Double3 a, Double3 b) in MeshTestData.Segments(rng, 400, 13, 0.1))
        {
            List<int> expected = MeshTestData.BruteCapsule(mesh, a, b, radius);
            int n = bvh.CollectCapsule(a, b, radius, buffer);
            Assert.Equal(expected, buffer.Take(n).Order().ToList());
            if (n > 0) nonEmpty++;
        }
        Assert.True(nonEmpty > 50);
    }

    [Fact]
    public void CapsuleTruncationReportsTheTotal()
    {
        TriangleMesh mesh = ProceduralMeshes.Grid(10, 10);
        var bvh = TriangleBvh.Build(mesh);
        Span<int> small = stackalloc int[5];
        int total = bvh.CollectCapsule(new Double3(-1, 5, 0), new Double3(11, 5, 0), 0.1, small);
        // The line y = 5 ± 0.1 crosses the boxes of the two rows of quads it borders: 2 rows × 10 quads × 2.
        Assert.Equal(40, total);
    }

    [Fact]
    public void DegenerateSegmentsNeverHit()
    {
        var bvh = TriangleBvh.Build(ProceduralMeshes.Grid(4, 4));
        var p = new Double3(1.5, 1.5, 0); // on the grid, but a point is no segment
        Assert.False(bvh.AnyHit(p, p));
        Assert.False(bvh.ClosestHit(p, p, out _));
        var nan = new Double3(double.NaN, 0, 0);
        Assert.False(bvh.AnyHit(nan, p));
        Assert.False(bvh.ClosestHit(p, nan, out _));
    }
}
