using System;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

/// <summary>
/// Rays must never slip between triangles: the oracle is topology (a segment from inside a closed mesh to
/// far outside must cross it; a segment through a grid point crosses the grid), so every expected answer is
/// "hit", with no tolerance.
/// </summary>
public class WatertightnessTests
{
    [Fact]
    public void SegmentsFromInsideAClosedSphereAlwaysHit()
    {
        TriangleMesh mesh = ProceduralMeshes.UvSphere(32, 64, 1f);
        var bvh = TriangleBvh.Build(mesh);
        var rng = new Random(5);
        for (int i = 0; i < 20000; i++)
        {
            // Origins within radius 0.9, inside the inscribed polyhedron (its faces are ≥ cos(π/32) ≈ 0.995 out).
            Double3 a = MeshTestData.UnitVector(rng) * (0.9 * Math.Cbrt(rng.NextDouble()));
            Double3 b = a + MeshTestData.UnitVector(rng) * 3;
            Assert.True(bvh.AnyHit(a, b), $"any-hit slipped: {a} → {b}");
            Assert.True(bvh.ClosestHit(a, b, out _), $"closest-hit slipped: {a} → {b}");
        }
    }

    [Fact]
    public void SegmentsFromInsideAClosedCubeThroughItsVerticesAlwaysHit()
    {
        TriangleMesh mesh = ProceduralMeshes.Cube(6, 1f);
        var bvh = TriangleBvh.Build(mesh);
        var rng = new Random(6);
        for (int i = 0; i < 10000; i++)
        {
            Double3 a = MeshTestData.Point(rng, 0.9);
            // Aim exactly at a surface vertex (edges and corners of the cube included) and go twice as far.
            Double3 v = mesh.GetVertex(rng.Next(mesh.VertexCount));
            Double3 b = a + (v - a) * 2;
            Assert.True(bvh.ClosestHit(a, b, out MeshHit hit), $"slipped through vertex {v} from {a}");
            Assert.True(bvh.AnyHit(a, b));
            // It crossed the surface at (or within rounding of) the vertex: t ≈ 1/2.
            Assert.True(Math.Abs(hit.T - 0.5) < 1e-9, $"t = {hit.T}");
        }
    }

    [Fact]
    public void SegmentsThroughGridVerticesAndEdgesNeverSlipThrough()
    {
        // Integer-spaced flat grid: vertices and edge midpoints are exact floats, so these segments pass
        // exactly through vertices and shared edges — the worst case for a non-watertight test.
        const int n = 40;
        TriangleMesh mesh = ProceduralMeshes.Grid(n, n, -20, -20, 0);
        var bvh = TriangleBvh.Build(mesh);
        var rng = new Random(8);
        int slips = 0;
        for (int i = 0; i < 10000; i++)
        {
            int gi = rng.Next(1, n), gj = rng.Next(1, n);
            var target = new Double3(-20 + gi, -20 + gj, 0);
            switch (i % 4)
            {
                case 1: target += new Double3(0.5, 0, 0); break;   // horizontal edge midpoint
                case 2: target += new Double3(0, 0.5, 0); break;   // vertical edge midpoint
                case 3: target += new Double3(0.5, 0.5, 0); break; // diagonal edge midpoint
            }
            // Straight down (axis-aligned: the shear vanishes, edge functions are exactly 0) or from a random point above.
            Double3 a = i % 8 < 4 ? target + new Double3(0, 0, 3) : target + new Double3(MeshTestData.Uniform(rng, -10, 10), MeshTestData.Uniform(rng, -10, 10), MeshTestData.Uniform(rng, 0.5, 10));
            Double3 b = a + (target - a) * 2;
            if (!bvh.AnyHit(a, b) || !bvh.ClosestHit(a, b, out _)) slips++;
        }
        Assert.Equal(0, slips);
    }

    [Fact]
    public void SegmentsThroughVerticesOfARandomlyBumpedGridNeverSlipThrough()
    {
        // Non-planar fans around each vertex: the transformed vertex is generally not exactly on the ray, but
        // the shared-edge sign consistency must still cover every direction.
        var rng = new Random(9);
        TriangleMesh mesh = MeshTestData.BumpyGrid(rng, 30);
        var bvh = TriangleBvh.Build(mesh);
        for (int i = 0; i < 10000; i++)
        {
            int gi = rng.Next(1, 30), gj = rng.Next(1, 30);
            Double3 v = mesh.GetVertex(gj * 31 + gi);
            Double3 a = v + new Double3(MeshTestData.Uniform(rng, -1, 1), MeshTestData.Uniform(rng, -1, 1), MeshTestData.Uniform(rng, 1, 5));
            Double3 b = a + (v - a) * 2;
            Assert.True(bvh.AnyHit(a, b), $"slipped through {v} from {a}");
        }
    }

    [Fact]
    public void SingleTriangleMatchesCramersRuleAwayFromEdges()
    {
        // Independent oracle: solve a + t·d = v0 + u·e1 + v·e2 by Cramer's rule. Cases are drawn at least 1e-3
        // inside or outside in barycentric terms and at incidence |cos| ≥ 0.05, where both double computations
        // carry errors below ~1e-12, far under the 1e-9 tolerance and the 1e-3 margin.
        var rng = new Random(12);
        int inside = 0, outside = 0;
        for (int i = 0; i < 20000; i++)
        {
            float[] p = new float[9];
            for (int k = 0; k < 9; k++) p[k] = (float)MeshTestData.Uniform(rng, -2, 2);
            Double3 v0 = new(p[0], p[1], p[2]), v1 = new(p[3], p[4], p[5]), v2 = new(p[6], p[7], p[8]);
            Double3 a = MeshTestData.Point(rng, 3), b = MeshTestData.Point(rng, 3);
            Double3 d = b - a, e1 = v1 - v0, e2 = v2 - v0, s = a - v0;
            var normal = Double3.Cross(e1, e2);
            double det = -Double3.Dot(d, normal);
            if (Math.Abs(det) < 0.05 * d.Length() * normal.Length()) continue;
            double t = Double3.Dot(s, normal) / det;
            double u = -Double3.Dot(d, Double3.Cross(s, e2)) / det;
            double v = -Double3.Dot(d, Double3.Cross(e1, s)) / det;
            double margin = Math.Min(Math.Min(u, v), Math.Min(1 - u - v, Math.Min(t, 1 - t)));
            if (Math.Abs(margin) < 1e-3) continue;
            bool hit = WatertightTriangle.Intersect(a, b, p[0], p[1], p[2], p[3], p[4], p[5], p[6], p[7], p[8], 1.0,
                out double wt, out double wu, out double wv);
            Assert.Equal(margin > 0, hit);
            if (!hit) { outside++; continue; }
            inside++;
            Assert.True(Math.Abs(wt - t) < 1e-9 && Math.Abs(wu - u) < 1e-9 && Math.Abs(wv - v) < 1e-9,
                $"({wt}, {wu}, {wv}) vs ({t}, {u}, {v})");
        }
        Assert.True(inside > 500 && outside > 500);
    }
}
