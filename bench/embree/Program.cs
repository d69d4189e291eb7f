using System;
using System.Diagnostics;
using System.IO;
using XPrimeRay.Benchmarks.Blas;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.BlasCompare;

/// <summary>
/// Our side of the BLAS comparison with Embree, one measuring round per process (run.sh interleaves the rounds with
/// Embree's on one pinned CPU and compares). <c>BlasCompare &lt;workdir&gt; --write</c> writes the shared scene file;
/// <c>BlasCompare &lt;workdir&gt; --import FILE</c> times one mesh import (<see cref="ImportTiming"/>);
/// <c>BlasCompare &lt;workdir&gt; --pass2 SCENE</c> times the renderer's frame beside the kernel (<see cref="Pass2Timing"/>);
/// <c>BlasCompare &lt;workdir&gt;</c> times our build (1 thread and all cores) and single-threaded closest-hit queries of
/// the scene's primary rays, prints one line of <c>key=value</c> fields and writes our hit mask.
/// </summary>
internal static class Program
{
    private static int Main(string[] args)
    {
        if (args.Length < 1) { Console.Error.WriteLine("usage: BlasCompare <workdir> [--write | --import FILE | --pass2 SCENE.json]"); return 2; }
        if (args.Length > 2 && args[1] == "--import") return ImportTiming.Run(args[2]);
        if (args.Length > 2 && args[1] == "--pass2") return Pass2Timing.Run(args[2]);
        string dir = args[0];
        Directory.CreateDirectory(dir);
        string scenePath = Path.Combine(dir, "scene.bin"), ourMask = Path.Combine(dir, "ours.mask");

        TriangleMesh mesh = BlasWorkload.Mesh();
        (Double3 A, Double3 B)[] rays = BlasWorkload.PrimaryRays();
        if (args.Length > 1 && args[1] == "--write")
        {
            BlasWorkload.Write(scenePath, mesh, rays);
            WriteCliScene(dir, mesh);
            ImportTiming.WriteGlb(Path.Combine(dir, "terrain.glb"), mesh);
            return 0;
        }

        (double build1, double build1Cpu) = Best(5, () => TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 1 }));
        (double buildN, _) = Best(5, () => TriangleBvh.Build(mesh));
        long before = GC.GetTotalAllocatedBytes(true);
        TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 1 });
        double buildMb = (GC.GetTotalAllocatedBytes(true) - before) / 1e6;
        var bvh = TriangleBvh.Build(mesh);
        byte[] mask = new byte[rays.Length];
        (double trace, double traceCpu) = Best(7, () =>
        {
            for (int i = 0; i < rays.Length; i++) mask[i] = bvh.ClosestHit(rays[i].A, rays[i].B, out _) ? (byte)1 : (byte)0;
        });
        // The binary tree the wide one is collapsed from, on the same rays: its cost, and that every hit is the same.
        var binaryHits = new MeshHit[rays.Length];
        (_, double traceBinaryCpu) = Best(3, () =>
        {
            for (int i = 0; i < rays.Length; i++) bvh.ClosestHitBinary(rays[i].A, rays[i].B, out binaryHits[i]);
        });
        int sameAsBinary = 0;
        for (int i = 0; i < rays.Length; i++)
        {
            bool found = bvh.ClosestHit(rays[i].A, rays[i].B, out MeshHit h);
            MeshHit b = binaryHits[i];
            if (found == (mask[i] == 1) && (!found || (h.Triangle == b.Triangle && h.T == b.T && h.U == b.U && h.V == b.V))) sameAsBinary++;
        }
        File.WriteAllBytes(ourMask, mask);
        long hits = 0;
        foreach (byte m in mask) hits += m;
        Console.WriteLine($"ours    triangles={mesh.TriangleCount}  build_1thread_s={build1:F4}  build_cpu_s={build1Cpu:F4}  " +
                          $"build_{Environment.ProcessorCount}threads_s={buildN:F4}  build_allocated_mb={buildMb:F1}  " +
                          $"trace_s={trace:F4}  trace_cpu_s={traceCpu:F4}  rays_per_s={rays.Length / trace:F0}  trace_binary_cpu_s={traceBinaryCpu:F4}  " +
                          $"same_hits_as_binary={sameAsBinary}  hits={hits}  depth={bvh.Depth}  nodes={bvh.Nodes.Length}  wide_nodes={bvh.Wide?.NodeCount ?? 0}");
        return 0;
    }

    /// <summary>
    /// The same mesh (terrain.obj) and camera as a scene for the CLI (straight.json: no fields, no metric, solid
    /// background; straight-1px.json: the same at 1×1 pixel, the process's fixed cost), so run.sh can set the
    /// renderer's whole per-ray cost beside the kernel's on the same rays.
    /// </summary>
    private static void WriteCliScene(string dir, TriangleMesh mesh)
    {
        var inv = System.Globalization.CultureInfo.InvariantCulture;
        using (var w = new StreamWriter(Path.Combine(dir, "terrain.obj")))
        {
            ReadOnlySpan<float> p = mesh.Positions;
            for (int v = 0; v < p.Length; v += 3) w.WriteLine(string.Create(inv, $"v {p[v]:R} {p[v + 1]:R} {p[v + 2]:R}"));
            ReadOnlySpan<int> idx = mesh.Indices;
            for (int t = 0; t < idx.Length; t += 3) w.WriteLine($"f {idx[t] + 1} {idx[t + 1] + 1} {idx[t + 2] + 1}");
        }
        Double3 e = BlasWorkload.Eye, l = BlasWorkload.Target;
        foreach ((string name, int w, int h) in new[] { ("straight.json", BlasWorkload.Width, BlasWorkload.Height), ("straight-1px.json", 1, 1) })
            File.WriteAllText(Path.Combine(dir, name), string.Create(inv, $$"""
            {
              "format": "xprimeray-scene/1",
              "name": "blas-compare-terrain",
              "camera": { "position": [{{e.X:R}}, {{e.Y:R}}, {{e.Z:R}}], "lookAt": [{{l.X:R}}, {{l.Y:R}}, {{l.Z:R}}], "fovY": 60, "resolution": [{{w}}, {{h}}] },
              "meshes": { "terrain": { "file": "terrain.obj" } },
              "objects": [ { "name": "terrain", "type": "mesh", "mesh": "terrain" } ],
              "background": { "type": "solid", "color": [0, 0, 0] }
            }
            """));
    }

    /// <summary>
    /// Best wall time and best process CPU time of <paramref name="repeats"/> runs after one warm-up (JIT,
    /// tiering, caches). CPU time excludes the time other jobs hold the core on a shared machine.
    /// </summary>
    private static (double Wall, double Cpu) Best(int repeats, Action work)
    {
        work();
        double best = double.PositiveInfinity, bestCpu = double.PositiveInfinity;
        for (int r = 0; r < repeats; r++)
        {
            TimeSpan cpu0 = Environment.CpuUsage.TotalTime;
            var sw = Stopwatch.StartNew();
            work();
            best = Math.Min(best, sw.Elapsed.TotalSeconds);
            bestCpu = Math.Min(bestCpu, (Environment.CpuUsage.TotalTime - cpu0).TotalSeconds);
        }
        return (best, bestCpu);
    }
}
