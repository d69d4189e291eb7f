using System;
using XPrimeRay.RendererCore.Common;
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
    public void LegacyAndCoreAgreeExactlyWithGlassMirrorsShadowsAndIndexJumps()
    {
        // A diffuse ball in front of an n = 1.5 slab field: Legacy integrates each chain to its end before Pass-2, so the
        // slab's Fresnel loss lies beyond the ball's hit there and must not dim it (the loss is read at the hit segment).
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0, 0.8, 4)), Width = 40, Height = 24, SamplesPerPixel = 2 },
            Fields = [new FieldSourceDesc { Path = "fields/slab", Shape = XPrimeRay.RendererCore.Fields.FieldShapeType.BoxVolume, A = 1, B = 0, Amplitude = 0.5,
                WorldFromLocal = Affine3.FromTrs(new Double3(0.3, 0.7, -1.5), default, new Double3(1.5, 0.7, 0.2)) }],
            Primitives =
            [
                new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane },
                new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0.4, 0.5, 0), default, new Double3(0.4, 0.4, 0.4)) },
                new PrimitiveDesc { Path = "objects/glass", Kind = PrimitiveKind.Sphere, MaterialIndex = 1, WorldFromLocal = Affine3.FromTrs(new Double3(-0.7, 0.5, 0.5), default, new Double3(0.45, 0.45, 0.45)) },
                new PrimitiveDesc { Path = "objects/mirror", Kind = PrimitiveKind.Box, MaterialIndex = 2, WorldFromLocal = Affine3.FromTrs(new Double3(-1.5, 1, -1), new Double3(0, 40, 0), new Double3(0.8, 1, 0.05)) },
            ],
            Materials = [new MaterialDesc(), new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric }, new MaterialDesc { Name = "mirror", Kind = MaterialKind.Mirror }],
            Render = new RenderSettingsDesc { Seed = 3 },
        };
        CompareResult r = CompareBackend.Run(
            new CompareSide("a", scene, new LegacyBackend(), new RenderOptions { Threads = 1 }),
            new CompareSide("b", scene, new CoreBackend(), new RenderOptions { Threads = 2 }));
        Assert.True(r.StatsB.SecondaryRays > 0, "the glass and the mirror must spawn rays");
        Assert.Equal(0, r.Metrics.Rmse);
        Assert.Equal(0, r.Metrics.HitMaskMismatches);
        OrchestrationScenes.AssertIdentical(r.A, r.B);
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
