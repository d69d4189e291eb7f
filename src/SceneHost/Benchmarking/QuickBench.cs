using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Benchmarking;

/// <summary>One scene's numbers from <see cref="QuickBench"/>.</summary>
public sealed record BenchResult(
    string Scene, int Width, int Height, long Rays, long Steps,
    double MsPerFrameOneThread, double MsPerFrameAllThreads, int Threads,
    double StepsPerSecondPerCore, double RaysPerSecondAllThreads, double AllocatedBytesPerRay);

/// <summary>
/// The numbers behind <c>xprimeray bench</c>: integration steps per second per core, rays per second and
/// milliseconds per frame for each scene, and bytes allocated per ray on the transport hot path. Each
/// frame is rendered once to warm the JIT, then timed as the best of <c>repeats</c> runs.
/// </summary>
public static class QuickBench
{
    public static BenchResult Run(string scenePath, int width, int height, int threads, int repeats = 3)
    {
        SceneDescription scene = SceneLoading.Load(scenePath);
        scene = scene with { Camera = scene.Camera with { Width = width, Height = height, SamplesPerPixel = 1 } };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);

        var warm = new RenderStats();
        FrameRenderer.Render(snapshot, new RenderOptions { Threads = threads }, warm);
        (double oneMs, RenderStats oneStats) = Best(snapshot, 1, repeats);
        (double allMs, _) = Best(snapshot, threads, repeats);
        double transportSeconds = oneStats.TransportMilliseconds / 1000;

        return new BenchResult(Path.GetFileNameWithoutExtension(scenePath), width, height, oneStats.Rays, oneStats.Steps,
            oneMs, allMs, threads, transportSeconds > 0 ? oneStats.Steps / transportSeconds : 0,
            allMs > 0 ? oneStats.Rays / (allMs / 1000) : 0, AllocatedBytesPerRay(snapshot));
    }

    private static (double Ms, RenderStats Stats) Best(SceneSnapshot snapshot, int threads, int repeats)
    {
        double best = double.PositiveInfinity;
        RenderStats last = new();
        for (int i = 0; i < repeats; i++)
        {
            var stats = new RenderStats();
            var clock = Stopwatch.StartNew();
            FrameRenderer.Render(snapshot, new RenderOptions { Threads = threads }, stats);
            best = Math.Min(best, clock.Elapsed.TotalMilliseconds);
            last = stats;
        }
        return (best, last);
    }

    /// <summary>Bytes allocated per camera ray by transport alone (one thread, counting sink, after warm-up).</summary>
    public static double AllocatedBytesPerRay(SceneSnapshot snapshot)
    {
        var probe = new AllocationProbe(snapshot);
        TransportSelector.Run(snapshot, probe);
        return probe.BytesPerRay;
    }

    private sealed class AllocationProbe : ITransportConsumer
    {
        private readonly SceneSnapshot _snapshot;
        public double BytesPerRay;

        public AllocationProbe(SceneSnapshot snapshot) { _snapshot = snapshot; }

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            var camera = new FilmCamera(_snapshot.Camera); // the scene's own model, as the frame traces it
            TraceAll(transport, camera); // warm-up: JIT and static initialisation allocate once
            long before = GC.GetAllocatedBytesForCurrentThread();
            long rays = TraceAll(transport, camera);
            BytesPerRay = (double)(GC.GetAllocatedBytesForCurrentThread() - before) / Math.Max(1, rays);
        }

        private static long TraceAll<TTransport>(in TTransport transport, in FilmCamera camera) where TTransport : struct, IRayTransport
        {
            long rays = 0;
            for (int y = 0; y < camera.Height; y += 4)
            for (int x = 0; x < camera.Width; x += 4)
            {
                if (!camera.TryGenerateRay(x + 0.5, y + 0.5, 0.5, 0.5, out RayState3 ray)) continue;
                var sink = new CountingSink();
                transport.Advance(ray, ref sink);
                rays++;
            }
            return rays;
        }
    }

    private struct CountingSink : ISegmentSink
    {
        public int Count;
        public bool Accept(in RaySeg segment) { Count++; return true; }
    }

    /// <summary>The bundled scenes next to the program.</summary>
    public static IReadOnlyList<string> BundledScenes()
    {
        string dir = Path.Combine(AppContext.BaseDirectory, "scenes");
        var list = new List<string>(Directory.Exists(dir) ? Directory.GetFiles(dir, "*.json") : []);
        list.Sort(StringComparer.Ordinal);
        return list;
    }
}
