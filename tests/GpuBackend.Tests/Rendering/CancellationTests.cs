using System;
using System.Threading;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Rendering;

/// <summary>A cancelled frame keeps the rows whose every sample was traced, as the CPU backends do.</summary>
[Collection(DeviceCollection.Name)]
public sealed class CancellationTests(SharedDevice shared)
{
    [Fact]
    public void CancellingAfterTheFirstBatchKeepsItsRows()
    {
        SceneDescription scene = Scenes.Load("kerr-disk", 16, 8);
        FilmBuffer full = shared.Backend.RenderFrame(scene, new RenderOptions(), new RenderStats());
        using var cancel = new CancellationTokenSource();
        // Batches of 2.5 rows: after the first, rows 0–1 are complete and row 2 is half traced.
        var backend = new GpuRenderBackend(shared.Device) { BatchRays = 40 };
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
