using System;
using System.Diagnostics;
using System.IO;
using XPrimeRay.Benchmarks.Blas;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.BlasCompare;

/// <summary>
/// Side-by-side BLAS comparison: writes the shared scene, times our build (1 thread and all cores) and
/// single-threaded primary rays, and — given the Embree harness executable — runs it on the same file and
/// reports throughput ratio and hit-mask agreement.
/// Usage: <c>BlasCompare &lt;workdir&gt; [embree_bench executable]</c>.
/// </summary>
internal static class Program
{
    private static int Main(string[] args)
    {
        if (args.Length < 1) { Console.Error.WriteLine("usage: BlasCompare <workdir> [embree_bench]"); return 2; }
        string dir = args[0];
        Directory.CreateDirectory(dir);
        string scenePath = Path.Combine(dir, "scene.bin"), ourMask = Path.Combine(dir, "ours.mask"), embreeMask = Path.Combine(dir, "embree.mask");

        TriangleMesh mesh = BlasWorkload.Mesh();
        (Double3 A, Double3 B)[] rays = BlasWorkload.PrimaryRays();
        BlasWorkload.Write(scenePath, mesh, rays);

        (double build1, double build1Cpu) = Best(5, () => TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 1 }));
        (double buildN, _) = Best(5, () => TriangleBvh.Build(mesh));
        long before = GC.GetTotalAllocatedBytes(true);
        TriangleBvh.Build(mesh, new TriangleBvhBuildOptions { MaxDegreeOfParallelism = 1 });
        double buildMb = (GC.GetTotalAllocatedBytes(true) - before) / 1e6;
        TriangleBvh bvh = TriangleBvh.Build(mesh);
        var mask = new byte[rays.Length];
        (double trace, double traceCpu) = Best(7, () =>
        {
            for (int i = 0; i < rays.Length; i++) mask[i] = bvh.ClosestHit(rays[i].A, rays[i].B, out _) ? (byte)1 : (byte)0;
        });
        File.WriteAllBytes(ourMask, mask);
        long hits = 0;
        foreach (byte m in mask) hits += m;
        Console.WriteLine($"ours    triangles={mesh.TriangleCount}  build_1thread_s={build1:F4}  build_cpu_s={build1Cpu:F4}  " +
                          $"build_{Environment.ProcessorCount}threads_s={buildN:F4}  build_allocated_mb={buildMb:F1}  " +
                          $"trace_s={trace:F4}  trace_cpu_s={traceCpu:F4}  rays_per_s={rays.Length / trace:F0}  hits={hits}  depth={bvh.Depth}  nodes={bvh.Nodes.Length}");

        if (args.Length < 2) return 0;
        var psi = new ProcessStartInfo(args[1]) { RedirectStandardOutput = true };
        psi.ArgumentList.Add(scenePath);
        psi.ArgumentList.Add(embreeMask);
        using Process p = Process.Start(psi)!;
        string output = p.StandardOutput.ReadToEnd();
        p.WaitForExit();
        Console.Write(output);
        if (p.ExitCode != 0) { Console.Error.WriteLine($"embree harness failed ({p.ExitCode})"); return 1; }

        byte[] theirs = File.ReadAllBytes(embreeMask);
        int agree = 0;
        for (int i = 0; i < mask.Length; i++) if (mask[i] == theirs[i]) agree++;
        double embreeRate = ParseField(output, "rays_per_s"), embreeBuild = ParseField(output, "build_1thread_s");
        double embreeBuildCpu = ParseField(output, "build_cpu_s"), embreeTraceCpu = ParseField(output, "trace_cpu_s");
        Console.WriteLine($"compare mask_agreement={100.0 * agree / mask.Length:F4}%  ({mask.Length - agree} of {mask.Length} differ)  " +
                          $"throughput_ratio_ours_over_embree={rays.Length / trace / embreeRate:F3}  build_ratio_ours_over_embree_1thread={build1 / embreeBuild:F2}  " +
                          $"cpu_time: throughput_ratio={embreeTraceCpu / traceCpu:F3}  build_ratio={build1Cpu / embreeBuildCpu:F2}");
        return 0;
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

    private static double ParseField(string line, string key)
    {
        int i = line.IndexOf(key + "=", StringComparison.Ordinal) + key.Length + 1;
        int j = i;
        while (j < line.Length && !char.IsWhiteSpace(line[j])) j++;
        return double.Parse(line.AsSpan(i, j - i), System.Globalization.CultureInfo.InvariantCulture);
    }
}
