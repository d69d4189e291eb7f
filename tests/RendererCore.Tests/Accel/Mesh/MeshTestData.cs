using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

/// <summary>Seeded meshes, segments and the brute-force oracles the BLAS tests compare against.</summary>
internal static class MeshTestData
{
    public static double Uniform(Random rng, double lo, double hi) => lo + (hi - lo) * rng.NextDouble();

    public static Double3 Point(Random rng, double halfWidth) =>
        new(Uniform(rng, -halfWidth, halfWidth), Uniform(rng, -halfWidth, halfWidth), Uniform(rng, -halfWidth, halfWidth));

    public static Double3 UnitVector(Random rng)
    {
        while (true)
        {
            Double3 p = Point(rng, 1);
            double l = p.Length();
            if (l > 0.1 && l <= 1) return p / l;
        }
    }

    /// <summary>Triangles with random corners in [−w, w]³, sizes from slivers to a third of the box.</summary>
    public static TriangleMesh RandomTriangles(Random rng, int count, double halfWidth)
    {
        float[] pos = new float[9 * count];
        int[] idx = new int[3 * count];
        for (int t = 0; t < count; t++)
        {
            Double3 c = Point(rng, halfWidth);
            double size = halfWidth * Math.Pow(10, Uniform(rng, -2, -0.5));
            for (int k = 0; k < 3; k++)
            {
                Double3 p = c + Point(rng, size);
                pos[9 * t + 3 * k] = (float)p.X; pos[9 * t + 3 * k + 1] = (float)p.Y; pos[9 * t + 3 * k + 2] = (float)p.Z;
                idx[3 * t + k] = 3 * t + k;
            }
        }
        return new TriangleMesh(pos, idx);
    }

    /// <summary>A terrain-like grid with random heights: shared vertices, many near-coplanar neighbours.</summary>
    public static TriangleMesh BumpyGrid(Random rng, int n)
    {
        float[] heights = new float[(n + 1) * (n + 1)];
        for (int i = 0; i < heights.Length; i++) heights[i] = (float)Uniform(rng, -0.5, 0.5);
        return ProceduralMeshes.Grid(n, n, -n / 2f, -n / 2f, 0, 1, (i, j) => heights[j * (n + 1) + i]);
    }

    /// <summary>Segments with both ends in [−w, w]³ (so many start inside the mesh's box) and lengths of all scales.</summary>
    /// <remarks><paramref name="zScale"/> &lt; 1 flattens the segments towards z = 0, for height-field meshes.</remarks>
    public static (Double3 A, Double3 B)[] Segments(Random rng, int count, double halfWidth, double zScale = 1)
    {
        var s = new (Double3, Double3)[count];
        var flatten = new Double3(1, 1, zScale);
        for (int i = 0; i < count; i++)
        {
            Double3 a = Point(rng, halfWidth);
            double len = halfWidth * Math.Pow(10, Uniform(rng, -2, 0.5));
            Double3 b = a + UnitVector(rng) * len;
            s[i] = (Double3.Mul(a, flatten), Double3.Mul(b, flatten));
        }
        return s;
    }

    /// <summary>Brute-force closest hit: every triangle, smallest t, ties to the lowest index.</summary>
    public static bool BruteClosest(TriangleMesh mesh, Double3 a, Double3 b, out MeshHit hit)
    {
        hit = default;
        bool found = false;
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            if (!WatertightTriangle.Intersect(a, b, mesh, t, 1.0, out double tt, out double u, out double v)) continue;
            if (!found || tt < hit.T) { hit = new MeshHit(t, tt, u, v); found = true; }
        }
        return found;
    }

    /// <summary>Brute-force capsule broadphase: triangles whose exact box passes <see cref="Aabb3.OverlapsSegment"/>.</summary>
    public static List<int> BruteCapsule(TriangleMesh mesh, Double3 a, Double3 b, double radius)
    {
        var result = new List<int>();
        for (int t = 0; t < mesh.TriangleCount; t++)
        {
            if (mesh.Classify(t) != TriangleStatus.Valid) continue;
            mesh.TryGetTriangle(t, out Double3 v0, out Double3 v1, out Double3 v2);
            var box = new Aabb3(Double3.Min(v0, Double3.Min(v1, v2)), Double3.Max(v0, Double3.Max(v1, v2)));
            if (box.OverlapsSegment(a, b, radius)) result.Add(t);
        }
        return result;
    }
}
