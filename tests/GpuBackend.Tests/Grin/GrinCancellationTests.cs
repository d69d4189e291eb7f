using System;
using System.Threading;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Grin;

/// <summary>A cancelled GRIN frame keeps the bands whose Pass-2 finished, as the CPU backends keep the rows they finished.</summary>
[Collection(DeviceCollection.Name)]
public sealed class GrinCancellationTests(SharedDevice shared)
{
    [Fact]
    public void CancellingAfterTheFirstBandKeepsItsRows()
    {
        SceneDescription scene = Scenes.Load("default", 16, 8);
        FilmBuffer full = shared.Backend.RenderFrame(scene, new RenderOptions(), new RenderStats());
        using var cancel = new CancellationTokenSource();
        // Launches of 40 rays hold two whole 16-pixel rows: the first band is rows 0–1.
        var backend = new GpuRenderBackend(shared.Device) { GrinBatchRays = 40 };
        var options = new RenderOptions { Cancellation = cancel.Token, Progress = new Inline(_ => cancel.Cancel()) };
        FilmBuffer part = backend.RenderFrame(scene, options, new RenderStats());
        Assert.Equal(2, part.RowsDone);
        Assert.Equal(full.Radiance.AsSpan(0, 2 * 16 * 3).ToArray(), part.Radiance.AsSpan(0, 2 * 16 * 3).ToArray());
        Assert.All(part.Radiance.AsSpan(2 * 16 * 3).ToArray(), v => Assert.Equal(0f, v));
    }

    private sealed class Inline(Action<RenderProgress> report) : IProgress<RenderProgress>
    {
        public void Report(RenderProgress value) => report(value);
    }
}
