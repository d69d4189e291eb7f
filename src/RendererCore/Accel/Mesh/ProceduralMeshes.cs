using System;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Meshes generated in code, for tests, benchmarks and demos. Closed meshes share every vertex between
/// neighbouring triangles (no duplicated seams), so they are watertight as index meshes.
/// </summary>
public static class ProceduralMeshes
{
    /// <summary>
    /// A closed latitude/longitude sphere of <paramref name="radius"/> at the origin: <paramref name="rings"/> ≥ 2
    /// bands, <paramref name="segments"/> ≥ 3 around, single pole vertices, outward winding, 2·segments·(rings − 1) triangles.
    /// </summary>
    public static TriangleMesh UvSphere(int rings, int segments, float radius = 1f, Func<float, float, float, float>? displace = null)
    {
        if (rings < 2 || segments < 3) throw new ArgumentOutOfRangeException(nameof(rings), "need rings ≥ 2 and segments ≥ 3");
        int ringVerts = (rings - 1) * segments;
        float[] pos = new float[3 * (ringVerts + 2)];
        int north = ringVerts, south = ringVerts + 1;
        for (int r = 1; r < rings; r++)
        {
            double theta = Math.PI * r / rings;
            for (int s = 0; s < segments; s++)
            {
                double phi = 2 * Math.PI * s / segments;
                float x = (float)(Math.Sin(theta) * Math.Cos(phi)), y = (float)Math.Cos(theta), z = (float)(Math.Sin(theta) * Math.Sin(phi));
                float rr = radius * (displace?.Invoke(x, y, z) ?? 1f);
                int v = (r - 1) * segments + s;
                pos[3 * v] = rr * x; pos[3 * v + 1] = rr * y; pos[3 * v + 2] = rr * z;
            }
        }
        pos[3 * north + 1] = radius * (displace?.Invoke(0, 1, 0) ?? 1f);
        pos[3 * south + 1] = -radius * (displace?.Invoke(0, -1, 0) ?? 1f);

        int[] idx = new int[3 * 2 * segments * (rings - 1)];
        int k = 0;
        for (int s = 0; s < segments; s++)
        {
            int s1 = (s + 1) % segments;
            Tri(idx, ref k, north, s1, s);
            Tri(idx, ref k, south, (rings - 2) * segments + s, (rings - 2) * segments + s1);
        }
        for (int r = 0; r < rings - 2; r++)
            for (int s = 0; s < segments; s++)
            {
                int s1 = (s + 1) % segments;
                int a = r * segments + s, b = r * segments + s1, c = (r + 1) * segments + s, d = (r + 1) * segments + s1;
                Tri(idx, ref k, a, b, d);
                Tri(idx, ref k, a, d, c);
            }
        return new TriangleMesh(pos, idx);
    }

    /// <summary>
    /// A grid of nx × ny unit-spaced quads in the z = <paramref name="z"/> plane from (x0, y0), each split into two
    /// triangles along alternating diagonals; heights from <paramref name="height"/> (x, y) when given.
    /// </summary>
    public static TriangleMesh Grid(int nx, int ny, float x0 = 0, float y0 = 0, float z = 0, float spacing = 1,
        Func<int, int, float>? height = null)
    {
        float[] pos = new float[3 * (nx + 1) * (ny + 1)];
        for (int j = 0; j <= ny; j++)
            for (int i = 0; i <= nx; i++)
            {
                int v = j * (nx + 1) + i;
                pos[3 * v] = x0 + spacing * i;
                pos[3 * v + 1] = y0 + spacing * j;
                pos[3 * v + 2] = z + (height?.Invoke(i, j) ?? 0);
            }
        int[] idx = new int[6 * nx * ny];
        int k = 0;
        for (int j = 0; j < ny; j++)
            for (int i = 0; i < nx; i++)
            {
                int a = j * (nx + 1) + i, b = a + 1, c = a + nx + 1, d = c + 1;
                if (((i + j) & 1) == 0) { Tri(idx, ref k, a, b, d); Tri(idx, ref k, a, d, c); }
                else { Tri(idx, ref k, a, b, c); Tri(idx, ref k, b, d, c); }
            }
        return new TriangleMesh(pos, idx);
    }

    /// <summary>
    /// Rolling terrain of 2·n² triangles over [−1, 1]² in x/z (y up), heights a deterministic sum of sines
    /// (amplitude ≈ 0.15): a stand-in for a scanned landscape with many pixels hit and a horizon.
    /// </summary>
    public static TriangleMesh Terrain(int n)
    {
        float h = 2f / n;
        TriangleMesh flat = Grid(n, n, -1, -1, 0, h, (i, j) =>
        {
            double x = -1 + h * i, y = -1 + h * j;
            return (float)(0.08 * Math.Sin(5.1 * x + 1.3) * Math.Cos(4.3 * y) + 0.05 * Math.Sin(13.7 * x * y + 0.7)
                + 0.02 * Math.Sin(31 * x + 17 * y));
        });
        // Grid is in x/y with height in z: swap to x/z ground with y up (swapping two axes flips the winding back).
        float[] p = flat.Positions.ToArray();
        for (int v = 0; v < p.Length; v += 3) (p[v + 1], p[v + 2]) = (p[v + 2], p[v + 1]);
        int[] idx = flat.Indices.ToArray();
        for (int t = 0; t < idx.Length; t += 3) (idx[t + 1], idx[t + 2]) = (idx[t + 2], idx[t + 1]);
        return new TriangleMesh(p, idx);
    }

    /// <summary>
    /// The closed axis-aligned cube [−h, h]³ with each face an n × n grid sharing edge and corner vertices
    /// with its neighbours: 12·n² triangles, outward winding.
    /// </summary>
    public static TriangleMesh Cube(int n, float halfWidth = 1f)
    {
        // Vertices on the surface lattice of an (n+1)³ grid, deduplicated by lattice coordinate.
        int[] map = new int[(n + 1) * (n + 1) * (n + 1)];
        Array.Fill(map, -1);
        var pos = new System.Collections.Generic.List<float>();
        int Vertex(int i, int j, int k)
        {
            int key = (k * (n + 1) + j) * (n + 1) + i;
            if (map[key] < 0)
            {
                map[key] = pos.Count / 3;
                pos.Add(-halfWidth + 2 * halfWidth * i / n);
                pos.Add(-halfWidth + 2 * halfWidth * j / n);
                pos.Add(-halfWidth + 2 * halfWidth * k / n);
            }
            return map[key];
        }
        int[] idx = new int[3 * 12 * n * n];
        int t = 0;
        for (int axis = 0; axis < 3; axis++)
            for (int side = 0; side < 2; side++)
                for (int u = 0; u < n; u++)
                    for (int w = 0; w < n; w++)
                    {
                        int[] c = new int[4];
                        for (int q = 0; q < 4; q++)
                        {
                            int du = u + (q == 1 || q == 2 ? 1 : 0), dw = w + (q >= 2 ? 1 : 0);
                            int[] l = new int[3];
                            l[axis] = side * n; l[(axis + 1) % 3] = du; l[(axis + 2) % 3] = dw;
                            c[q] = Vertex(l[0], l[1], l[2]);
                        }
                        // (axis+1, axis+2) is a right-handed pair: counter-clockwise seen from +axis.
                        if (side == 1) { Tri(idx, ref t, c[0], c[1], c[2]); Tri(idx, ref t, c[0], c[2], c[3]); }
                        else { Tri(idx, ref t, c[0], c[2], c[1]); Tri(idx, ref t, c[0], c[3], c[2]); }
                    }
        return new TriangleMesh(pos.ToArray(), idx);
    }

    private static void Tri(int[] idx, ref int k, int a, int b, int c)
    {
        idx[k++] = a; idx[k++] = b; idx[k++] = c;
    }
}
