using System;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Tests.Scheduler;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.RenderBackends;

public class BackendTests
{
    [Fact]
    public void SelectorCreatesTheNamedBackendAndRejectsCompare()
    {
        Assert.IsType<LegacyBackend>(BackendSelector.Create(BackendMode.Legacy));
        Assert.IsType<CoreBackend>(BackendSelector.Create(BackendMode.Core));
        Assert.Equal(BackendMode.Core, BackendSelector.Create(BackendMode.Core).Mode);
        Assert.Throws<ArgumentException>(() => BackendSelector.Create(BackendMode.Compare));
        Assert.Throws<ArgumentOutOfRangeException>(() => BackendSelector.Create((BackendMode)9));
        Assert.Equal(BackendMode.Legacy, BackendSelector.Parse(" Legacy "));
        Assert.Equal(BackendMode.Core, BackendSelector.Parse("CORE"));
        Assert.Equal(BackendMode.Gpu, BackendSelector.Parse("GPU"));
        // The error lists every backend, the GPU one included.
        Assert.Contains("legacy, core or gpu", Assert.Throws<FormatException>(() => BackendSelector.Parse("cuda")).Message);
    }

    [Fact]
    public void TheGpuBackendIsAnErrorUntilAProgramRegistersIt()
    {
        // RendererCore has no GPU dependency: without a registration (this test assembly links none) Gpu says where it lives.
        var e = Assert.Throws<NotSupportedException>(() => BackendSelector.Create(BackendMode.Gpu));
        Assert.Contains("XPrimeRay.GpuBackend", e.Message);
        Assert.Throws<ArgumentException>(() => BackendSelector.Register(BackendMode.Core, () => new CoreBackend()));
    }

    [Fact]
    public void CompareOfLegacyAndCoreIsExactAndTimesTheSameStages()
    {
        SceneDescription scene = OrchestrationScenes.Lens(spp: 2);
        CompareResult r = CompareBackend.Run(
            new CompareSide("a", scene, new LegacyBackend(), new RenderOptions { Threads = 1 }),
            new CompareSide("b", scene, new CoreBackend(), new RenderOptions { Threads = 2 }));
        Assert.Equal(0, r.Metrics.Rmse);
        Assert.Equal(double.PositiveInfinity, r.Metrics.Psnr);
        Assert.Equal(0, r.Metrics.HitMaskMismatches);
        Assert.All(r.DifferenceImage, v => Assert.Equal(0f, v));
        OrchestrationScenes.AssertIdentical(r.A, r.B);
        // Legacy defers Pass-2 ("pass1", "pass2"); Core runs it on each segment inside the integration ("trace").
        foreach (string stage in new[] { "snapshot", "curvatureGrid" })
            Assert.True(r.Metrics.StageTimeRatio.TryGetValue(stage, out double ratio) && ratio > 0, $"stage {stage} has no ratio");
        Assert.Contains(r.StatsA.StageMilliseconds, kv => kv.Key == "pass2");
        Assert.Contains(r.StatsB.StageMilliseconds, kv => kv.Key == "trace");
    }

    [Fact]
    public void CompareOfTwoSampleCountsMeasuresARealDifference()
    {
        SceneDescription scene = OrchestrationScenes.Lens(spp: 1);
        CompareResult r = CompareBackend.Run(
            new CompareSide("a", scene, new CoreBackend(), new RenderOptions { Threads = 2 }),
            new CompareSide("b", scene with { Camera = scene.Camera with { SamplesPerPixel = 3 } }, new CoreBackend(), new RenderOptions { Threads = 2 }));
        // Independent recomputation of the RMSE from the two films.
        double sum = 0;
        for (int i = 0; i < r.A.Radiance.Length; i++) { double d = r.A.Radiance[i] - (double)r.B.Radiance[i]; sum += d * d; }
        Assert.True(r.Metrics.Rmse > 0);
        Assert.Equal(Math.Sqrt(sum / r.A.Radiance.Length), r.Metrics.Rmse, 12);
    }
}
