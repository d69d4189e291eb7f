using System;
using System.IO;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.Benchmarks.Blas;

/// <summary>
/// The BLAS benchmark scene shared by <see cref="BlasBenchmarks"/> and the Embree comparison harness
/// (bench/embree): a 401,408-triangle rolling terrain seen by a 512×512 pinhole camera from above the
/// ground, with the horizon in frame so both hits and misses occur.
/// </summary>
public static class BlasWorkload
{
    public const int TerrainResolution = 448; // 2·448² = 401,408 triangles
    public const int Width = 512, Height = 512;
    /// <summary>Segment length per primary ray: well past the terrain's far edge.</summary>
    public const double RayLength = 10;

    public static TriangleMesh Mesh() => ProceduralMeshes.Terrain(TerrainResolution);

    /// <summary>Camera position and the point it looks at (y up).</summary>
    public static readonly Double3 Eye = new(0.15, 0.45, -1.45), Target = new(0, -0.05, 0.2);

    /// <summary>Primary segments (A, B) in row-major pixel order, 60° vertical field of view.</summary>
    public static (Double3 A, Double3 B)[] PrimaryRays()
    {
        Double3 eye = Eye, target = Target;
        Double3 forward = (target - eye).Normalized();
        Double3 right = Double3.Cross(Double3.UnitY, forward).Normalized();
        var up = Double3.Cross(forward, right);
        double tanHalf = Math.Tan(Math.PI / 6);
        var rays = new (Double3, Double3)[Width * Height];
        for (int y = 0; y < Height; y++)
            for (int x = 0; x < Width; x++)
            {
                double sx = (2 * (x + 0.5) / Width - 1) * tanHalf, sy = (1 - 2 * (y + 0.5) / Height) * tanHalf;
                Double3 d = (forward + right * sx + up * sy).Normalized();
                rays[y * Width + x] = (eye, eye + d * RayLength);
            }
        return rays;
    }

    /// <summary>
    /// Binary exchange file for the Embree harness (little-endian): int32 vertexCount, int32 triangleCount,
    /// int32 rayCount, float32 xyz per vertex, int32 ×3 per triangle, float64 A.xyz B.xyz per ray.
    /// </summary>
    public static void Write(string path, TriangleMesh mesh, (Double3 A, Double3 B)[] rays)
    {
        using var w = new BinaryWriter(File.Create(path));
        w.Write(mesh.VertexCount); w.Write(mesh.TriangleCount); w.Write(rays.Length);
        foreach (float f in mesh.Positions) w.Write(f);
        foreach (int i in mesh.Indices) w.Write(i);
        foreach ((Double3 a, Double3 b) in rays)
        {
            w.Write(a.X); w.Write(a.Y); w.Write(a.Z); w.Write(b.X); w.Write(b.Y); w.Write(b.Z);
        }
    }
}
