using System;
using System.Diagnostics;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.GpuBackend.Benchmarking;

/// <summary>One backend's best frame: wall time, rays, integration steps, and the rates derived from them.</summary>
public readonly record struct BackendTiming(string Backend, double MsPerFrame, long Rays, long Steps)
{
    /// <summary>Frame time over all integration steps of the frame (every thread or device lane together).</summary>
    public double NsPerPhotonStep => Steps > 0 ? MsPerFrame * 1e6 / Steps : double.NaN;
    public double MraysPerSecond => MsPerFrame > 0 ? Rays / (MsPerFrame * 1e3) : double.NaN;
}

/// <summary>
/// Times one scene on one backend (the CPU's Core backend and the GPU backend side by side): one warm-up frame (JIT, kernel
/// compile), then the best of <c>repeats</c> whole frames, wall clock including snapshot, upload, shading and download.
/// </summary>
public static class SideBySideBench
{
    public static BackendTiming Time(string name, IRenderBackend backend, SceneDescription scene, int threads, int repeats)
    {
        var options = new RenderOptions { Threads = threads };
        backend.RenderFrame(scene, options, new RenderStats());
        double best = double.PositiveInfinity;
        long rays = 0, steps = 0;
        for (int i = 0; i < Math.Max(1, repeats); i++)
        {
            var stats = new RenderStats();
            long start = Stopwatch.GetTimestamp();
            backend.RenderFrame(scene, options, stats);
            double ms = Stopwatch.GetElapsedTime(start).TotalMilliseconds;
            if (ms < best) best = ms;
            rays = stats.Rays; steps = stats.Steps;
        }
        return new BackendTiming(name, best, rays, steps);
    }
}
