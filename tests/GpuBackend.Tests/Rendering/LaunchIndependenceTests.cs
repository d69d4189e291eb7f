using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Rendering;

/// <summary>A frame's output depends on the scene only, never on how its rays are split into kernel launches.</summary>
[Collection(DeviceCollection.Name)]
public sealed class LaunchIndependenceTests(SharedDevice shared)
{
    [Fact]
    public void BatchSizeDoesNotChangeTheFilm()
    {
        SceneDescription scene = Scenes.Load("kerr-disk", 20, 15, spp: 2);
        // 600 rays: one launch, launches of 97 (a prime: batches straddle pixels and rows), and of a single ray.
        FilmBuffer whole = Render(scene, 1 << 18), odd = Render(scene, 97), single = Render(scene, 1);
        Assert.Equal(whole.Radiance, odd.Radiance);
        Assert.Equal(whole.Radiance, single.Radiance);
        Assert.Equal(whole.Termination, odd.Termination);
        Assert.Equal(whole.StepCount, single.StepCount);
    }

    /// <summary>
    /// With geometry (device Pass-2, chains for the routed rays): bands of every row, of four rows (a 97-ray budget), and of one
    /// row with a single segment slot per routed ray, so each routed chain is traced again with room for all.
    /// </summary>
    [Fact]
    public void BandSizeAndSegmentSlotsDoNotChangeAFilmWithGeometry()
    {
        SceneDescription scene = Scenes.Load("kerr-disk", 20, 14);
        scene = scene with
        {
            Primitives =
            [
                new PrimitiveDesc { Path = "beside", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, 12, 8), default, new Double3(3, 3, 3)) },
                new PrimitiveDesc { Path = "front", Kind = PrimitiveKind.Box, WorldFromLocal = Affine3.FromTrs(new Double3(40, -9, -4), new Double3(20, 30, 0), new Double3(4, 4, 4)) },
            ],
            Render = scene.Render with { Footprints = false },
        };
        var stats = new RenderStats();
        FilmBuffer whole = RenderBands(scene, 1 << 14, 32, new RenderStats()), four = RenderBands(scene, 97, 3, new RenderStats()), one = RenderBands(scene, 1, 1, stats);
        Assert.True(stats.HostPass2Rays > 0, "no ray was routed to the host, so no chain was recorded");
        Assert.Equal(whole.Radiance, four.Radiance);
        Assert.Equal(whole.Radiance, one.Radiance);
        Assert.Equal(whole.Termination, one.Termination);
        Assert.Equal(whole.InstanceId, four.InstanceId);
        Assert.Equal(whole.StepCount, one.StepCount);
    }

    private FilmBuffer RenderBands(SceneDescription scene, int bandRays, int slots, RenderStats stats) =>
        new GpuRenderBackend(shared.Device) { GrinBatchRays = bandRays, GrinSlotsPerRay = slots }.RenderFrame(scene, new RenderOptions(), stats);

    private FilmBuffer Render(SceneDescription scene, int batch) =>
        new GpuRenderBackend(shared.Device) { BatchRays = batch }.RenderFrame(scene, new RenderOptions(), new RenderStats());
}
