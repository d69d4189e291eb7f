using System;
using System.Threading;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Support;

/// <summary>
/// Cancels a frame from its first progress report and checks what a cancelled frame must keep: exactly the rows finished
/// before the report, equal to an uncancelled render's, and nothing after them.
/// </summary>
public static class FirstLaunchCancellation
{
    /// <param name="shared">Renders the uncancelled reference frame.</param>
    /// <param name="scene">The frame to render twice.</param>
    /// <param name="backend">Launch sizes chosen so the first report comes after exactly <paramref name="rowsKept"/> whole rows.</param>
    /// <param name="rowsKept">The rows the cancelled frame must keep.</param>
    public static void AssertKeepsRows(SharedDevice shared, SceneDescription scene, GpuRenderBackend backend, int rowsKept)
    {
        FilmBuffer full = shared.Backend.RenderFrame(scene, new RenderOptions(), new RenderStats());
        using var cancel = new CancellationTokenSource();
        var options = new RenderOptions { Cancellation = cancel.Token, Progress = new Inline(_ => cancel.Cancel()) };
        FilmBuffer part = backend.RenderFrame(scene, options, new RenderStats());
        int kept = rowsKept * scene.Camera.Width * 3; // three radiance floats a pixel
        Assert.Equal(rowsKept, part.RowsDone);
        Assert.Equal(full.Radiance.AsSpan(0, kept).ToArray(), part.Radiance.AsSpan(0, kept).ToArray());
        Assert.All(part.Radiance.AsSpan(kept).ToArray(), v => Assert.Equal(0f, v));
    }

    /// <summary>Reports on the rendering thread, so the cancellation lands before the next launch starts.</summary>
    private sealed class Inline(Action<RenderProgress> report) : IProgress<RenderProgress>
    {
        public void Report(RenderProgress value) => report(value);
    }
}
