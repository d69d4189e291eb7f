using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Grin;

/// <summary>
/// A GRIN frame depends on the scene only: not on how many rays a launch takes (bands of whole rows) nor on how many
/// segment slots each ray the device Pass-2 routes to the host gets for its chain (rays with more are traced again with room
/// for all, which must give the same chain).
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class GrinLaunchIndependenceTests(SharedDevice shared)
{
    [Fact]
    public void BatchSizeAndSegmentSlotsDoNotChangeTheFilm()
    {
        SceneDescription scene = Scenes.Load("default", 20, 15, spp: 2);
        FilmBuffer wide = Render(scene, 1 << 14, 64);
        // One row per launch with a single slot per ray: every routed ray with more than one segment is traced a third time.
        var stats = new RenderStats();
        FilmBuffer narrow = Render(scene, 1, 1, stats);
        Assert.True(stats.HostPass2Rays > 0, "no ray was routed to the host, so no chain was recorded");
        FilmBuffer odd = Render(scene, 97, 3);
        Assert.Equal(wide.Radiance, narrow.Radiance);
        Assert.Equal(wide.Radiance, odd.Radiance);
        Assert.Equal(wide.Termination, narrow.Termination);
        Assert.Equal(wide.StepCount, odd.StepCount);
        Assert.Equal(wide.HitDistance, narrow.HitDistance);
    }

    private FilmBuffer Render(SceneDescription scene, int batch, int slots, RenderStats? stats = null) =>
        new GpuRenderBackend(shared.Device) { GrinBatchRays = batch, GrinSlotsPerRay = slots }.RenderFrame(scene, new RenderOptions(), stats ?? new RenderStats());
}
