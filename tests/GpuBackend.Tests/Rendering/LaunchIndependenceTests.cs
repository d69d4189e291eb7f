using XPrimeRay.GpuBackend.Tests.Support;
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

    private FilmBuffer Render(SceneDescription scene, int batch) =>
        new GpuRenderBackend(shared.Device) { BatchRays = batch }.RenderFrame(scene, new RenderOptions(), new RenderStats());
}
