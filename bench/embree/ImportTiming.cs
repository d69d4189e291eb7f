using System;
using System.IO;
using System.Text;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.SceneHost.Meshes;

namespace XPrimeRay.BlasCompare;

/// <summary>
/// Mesh-import speed on the benchmark mesh: writes it as a binary glTF (terrain.glb: positions and 32-bit indices in
/// one BIN chunk, what an exporter writes for an untextured mesh) beside the OBJ, and times
/// <see cref="MeshImporter.Import"/> of one file: the process's first import (JIT and first-touch page faults included,
/// what the CLI pays) and the best of three later ones, by process CPU time.
/// </summary>
internal static class ImportTiming
{
    public static void WriteGlb(string path, TriangleMesh mesh)
    {
        ReadOnlySpan<float> p = mesh.Positions;
        ReadOnlySpan<int> idx = mesh.Indices;
        float[] min = new float[] { float.MaxValue, float.MaxValue, float.MaxValue };
        float[] max = new float[] { float.MinValue, float.MinValue, float.MinValue };
        for (int i = 0; i < p.Length; i++) { min[i % 3] = Math.Min(min[i % 3], p[i]); max[i % 3] = Math.Max(max[i % 3], p[i]); }
        int positionBytes = 4 * p.Length, indexBytes = 4 * idx.Length;
        var inv = System.Globalization.CultureInfo.InvariantCulture;
        string json = string.Create(inv,
            $"{{\"asset\":{{\"version\":\"2.0\"}},\"scene\":0,\"scenes\":[{{\"nodes\":[0]}}],\"nodes\":[{{\"mesh\":0}}]," +
            $"\"meshes\":[{{\"primitives\":[{{\"attributes\":{{\"POSITION\":0}},\"indices\":1}}]}}]," +
            $"\"buffers\":[{{\"byteLength\":{positionBytes + indexBytes}}}]," +
            $"\"bufferViews\":[{{\"buffer\":0,\"byteOffset\":0,\"byteLength\":{positionBytes},\"target\":34962}}," +
            $"{{\"buffer\":0,\"byteOffset\":{positionBytes},\"byteLength\":{indexBytes},\"target\":34963}}]," +
            $"\"accessors\":[{{\"bufferView\":0,\"componentType\":5126,\"count\":{p.Length / 3},\"type\":\"VEC3\"," +
            $"\"min\":[{min[0]:R},{min[1]:R},{min[2]:R}],\"max\":[{max[0]:R},{max[1]:R},{max[2]:R}]}}," +
            $"{{\"bufferView\":1,\"componentType\":5125,\"count\":{idx.Length},\"type\":\"SCALAR\"}}]}}");
        byte[] jsonBytes = Encoding.UTF8.GetBytes(json);
        int jsonChunk = (jsonBytes.Length + 3) & ~3, binChunk = positionBytes + indexBytes; // both multiples of 4
        using var w = new BinaryWriter(File.Create(path));
        w.Write(0x46546C67u); w.Write(2u); w.Write((uint)(12 + 8 + jsonChunk + 8 + binChunk)); // "glTF", version, length
        w.Write((uint)jsonChunk); w.Write(0x4E4F534Au); w.Write(jsonBytes);                     // "JSON", space-padded
        for (int i = jsonBytes.Length; i < jsonChunk; i++) w.Write((byte)' ');
        w.Write((uint)binChunk); w.Write(0x004E4942u);                                         // "BIN\0"
        foreach (float f in p) w.Write(f);
        foreach (int i in idx) w.Write(i);
    }

    /// <summary>Prints one line: the file's size, triangles, the first import's CPU time and the best later one's.</summary>
    public static int Run(string path)
    {
        long bytes = new FileInfo(path).Length;
        TimeSpan c0 = Environment.CpuUsage.TotalTime;
        ImportedScene scene = MeshImporter.Import(path);
        double first = (Environment.CpuUsage.TotalTime - c0).TotalSeconds;
        double warm = double.PositiveInfinity;
        for (int r = 0; r < 3; r++)
        {
            c0 = Environment.CpuUsage.TotalTime;
            MeshImporter.Import(path);
            warm = Math.Min(warm, (Environment.CpuUsage.TotalTime - c0).TotalSeconds);
        }
        int triangles = 0;
        foreach (ImportedMesh m in scene.Meshes) triangles += m.Indices.Length / 3;
        Console.WriteLine($"import  file={Path.GetFileName(path)}  bytes={bytes}  triangles={triangles}  first_cpu_s={first:F4}  " +
                          $"warm_cpu_s={warm:F4}  first_mb_per_s={bytes / first / 1e6:F1}  warm_mb_per_s={bytes / warm / 1e6:F1}");
        return 0;
    }
}
