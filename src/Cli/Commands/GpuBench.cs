using System;
using System.Collections.Generic;
using System.Globalization;
using XPrimeRay.GpuBackend.Benchmarking;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray bench --backend gpu</c>: each scene on the CPU and on the GPU backend, side by side.</summary>
internal static class GpuBench
{
    public static int Print(IReadOnlyList<string> scenes, int width, int height, int threads, int repeats)
    {
        var inv = CultureInfo.InvariantCulture;
        IRenderBackend gpu = BackendSelector.Create(BackendMode.Gpu);
        string device = gpu is XPrimeRay.GpuBackend.GpuRenderBackend g
            ? (g.Device.IsCuda ? $"CUDA: {g.Device.Name}" : $"ILGPU CPU accelerator ({g.Device.Name}): not a GPU measurement") : "gpu";
        Console.WriteLine(string.Create(inv, $"{width}x{height}, 1 spp, best of {repeats}; cpu = core backend, {threads} threads; gpu = {device}"));
        Console.WriteLine("scene                      backend  ms/frame     Mrays/s   ns/photon-step   steps/ray");
        foreach (string path in scenes)
        {
            SceneDescription scene = SceneFileLoader.Load(path);
            scene = scene with { Camera = scene.Camera with { Width = width, Height = height, SamplesPerPixel = 1 } };
            string name = System.IO.Path.GetFileNameWithoutExtension(path);
            Row(name, SideBySideBench.Time("cpu", new CoreBackend(), scene, threads, repeats));
            try { Row(name, SideBySideBench.Time("gpu", gpu, scene, threads, repeats)); }
            catch (ConfigRefusedException e) { Console.WriteLine($"{name,-26} gpu      refused: {e.Message}"); }
        }
        return ExitCodes.Ok;
    }

    private static void Row(string scene, BackendTiming r) =>
        Console.WriteLine(string.Create(CultureInfo.InvariantCulture,
            $"{scene,-26} {r.Backend,-7}  {r.MsPerFrame,9:F1}  {r.MraysPerSecond,10:F3}  {r.NsPerPhotonStep,15:F1}  {(double)r.Steps / r.Rays,10:F1}"));
}
