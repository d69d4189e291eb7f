using System;
using System.IO;
using BenchmarkDotNet.Attributes;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost;

namespace XPrimeRay.Benchmarks;

/// <summary>Whole frames of the bundled default scene: how cost grows with pixels and threads.</summary>
public class FrameBenchmarks
{
    private SceneSnapshot _snapshot = null!;

    [Params(160, 320, 640)]
    public int Width { get; set; }

    [Params(1, 2)]
    public int Threads { get; set; }

    [GlobalSetup]
    public void Setup()
    {
        string path = Path.Combine(AppContext.BaseDirectory, "scenes", "default.json");
        var scene = SceneLoading.Load(path);
        scene = scene with { Camera = scene.Camera with { Width = Width, Height = Width * 9 / 16, SamplesPerPixel = 1 } };
        _snapshot = SnapshotBuilder.Build(scene);
    }

    [Benchmark(Description = "default scene frame")]
    public int Frame() => FrameRenderer.Render(_snapshot, new RenderOptions { Threads = Threads }, new RenderStats()).RowsDone;
}
