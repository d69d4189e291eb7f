using System;
using XPrimeRay.Benchmarks.Blas;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost;

namespace XPrimeRay.BlasCompare;

/// <summary>
/// The renderer's Pass-2 per straight ray against the BLAS kernel, in one process: the scene (straight.json, the
/// benchmark mesh and camera) is loaded and snapshotted once, then whole frames are rendered on one thread
/// (<see cref="FrameRenderer"/>: camera rays, transport, TLAS, BLAS, shadow rays, shading, film; no image encoding) and
/// timed by process CPU time, best of five after a warm-up, beside the kernel's closest-hit queries of the same
/// camera's rays on the same tree, and on the frame's shadow rays (one per lit hit, rebuilt here from the kernel's hits),
/// so the ratio can be taken like for like; a second snapshot with <c>render.shadows</c> off gives the frame without
/// them. Everything is divided by the camera rays (262,144).
/// </summary>
internal static class Pass2Timing
{
    public static int Run(string scenePath)
    {
        SceneDescription scene = SceneLoading.Load(scenePath);
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene, maxThreads: 1);
        var options = new RenderOptions { Threads = 1, RowsPerBand = 8 };
        RenderStats stats = new();
        FrameRenderer.Render(snapshot, options, stats); // warm-up: JIT, first-touch pages
        // PASS2_PROFILE=n: n more frames and nothing else, for a profiler.
        if (int.TryParse(Environment.GetEnvironmentVariable("PASS2_PROFILE"), out int profileFrames))
        {
            for (int i = 0; i < profileFrames; i++) FrameRenderer.Render(snapshot, options, new RenderStats());
            return 0;
        }
        double frame = Best(5, () => FrameRenderer.Render(snapshot, options, new RenderStats()));
        TriangleBvh bvh = snapshot.Meshes[0];
        (Double3 A, Double3 B)[] rays = BlasWorkload.PrimaryRays();
        long hits = 0;
        double kernel = Best(7, () =>
        {
            hits = 0;
            for (int i = 0; i < rays.Length; i++) hits += bvh.ClosestHit(rays[i].A, rays[i].B, out _) ? 1 : 0;
        });
        // The kernel on the frame's shadow rays too: from each hit, nudged off the surface, towards the light, as far as
        // the camera rays reach (the frame's run to the escape sphere; the box tests do not care how far past the mesh).
        Double3 toLight = -snapshot.Light.Direction.Normalized();
        var shadowRays = new System.Collections.Generic.List<(Double3 A, Double3 B)>();
        TriangleMesh mesh = bvh.Mesh;
        foreach ((Double3 a, Double3 b) in rays)
        {
            if (!bvh.ClosestHit(a, b, out MeshHit h)) continue;
            mesh.TryGetTriangle(h.Triangle, out Double3 v0, out Double3 v1, out Double3 v2);
            Double3 n = Double3.Cross(v1 - v0, v2 - v0).Normalized();
            if (Double3.Dot(n, b - a) > 0) n = -n;
            Double3 p = h.PointOn(a, b);
            if (Double3.Dot(n, toLight) <= 0) continue; // the frame traces no shadow ray from a surface facing away
            Double3 from = p + n * (SpawnedRays.Offset * (1 + p.MaxAbsComponent()));
            shadowRays.Add((from, from + toLight * (double.TryParse(Environment.GetEnvironmentVariable("SHADOW_LEN"), out double len) ? len : BlasWorkload.RayLength)));
        }
        long shadowHits = 0;
        double kernelShadows = Best(7, () =>
        {
            shadowHits = 0;
            foreach ((Double3 a, Double3 b) in shadowRays) shadowHits += bvh.ClosestHit(a, b, out _) ? 1 : 0;
        });
        // The same frame without shadow rays: what the 146,626 shadow rays cost.
        SceneSnapshot unshadowed = SnapshotBuilder.Build(scene with { Render = scene.Render with { Shadows = false } }, maxThreads: 1);
        double frameNoShadows = Best(5, () => FrameRenderer.Render(unshadowed, options, new RenderStats()));
        long cameraRays = rays.Length;
        Console.WriteLine($"pass2  camera_rays={cameraRays}  frame_rays={stats.Rays}  hits={stats.Hits}  kernel_hits={hits}  " +
                          $"shadow_rays={stats.SecondarySteps}  frame_cpu_s={frame:F4}  kernel_cpu_s={kernel:F4}  " +
                          $"frame_ns_per_ray={frame / cameraRays * 1e9:F1}  kernel_ns_per_ray={kernel / cameraRays * 1e9:F1}  ratio={frame / kernel:F3}  " +
                          $"frame_no_shadows_ns_per_ray={frameNoShadows / cameraRays * 1e9:F1}  ratio_no_shadows={frameNoShadows / kernel:F3}  " +
                          $"kernel_shadow_rays={shadowRays.Count}  kernel_shadow_hits={shadowHits}  kernel_shadow_cpu_s={kernelShadows:F4}  " +
                          $"ratio_like_for_like={frame / (kernel + kernelShadows):F3}");
        return 0;
    }

    private static double Best(int repeats, Action work)
    {
        work();
        double best = double.PositiveInfinity;
        for (int r = 0; r < repeats; r++)
        {
            TimeSpan cpu0 = Environment.CpuUsage.TotalTime;
            work();
            best = Math.Min(best, (Environment.CpuUsage.TotalTime - cpu0).TotalSeconds);
        }
        return best;
    }
}
