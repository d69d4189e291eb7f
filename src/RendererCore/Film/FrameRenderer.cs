using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// One-shot frames (charter §10–§11): every band, every sample, on the calling thread's band loop with
/// parallel rows. <c>Scheduler.FrameTaskGraph</c> overlaps bands; <c>Scheduler.FrameOrchestrator</c> renders
/// the same bands under per-step budgets for interactive hosts.
/// </summary>
public static class FrameRenderer
{
    public static FilmBuffer Render(SceneSnapshot snapshot, RenderOptions options, RenderStats stats)
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        Render(BandRenderers.Create(snapshot, film, options.MaxSegmentsPerRay, options.Overlay, threads: options.Threads), snapshot, options, stats);
        return film;
    }

    /// <summary>Renders every band of <paramref name="bands"/>' film with all of the camera's samples.</summary>
    public static void Render(IBandRenderer bands, SceneSnapshot snapshot, RenderOptions options, RenderStats stats)
    {
        FilmBuffer film = bands.Film;
        int spp = System.Math.Max(1, snapshot.Camera.SamplesPerPixel);
        int rowsPerBand = System.Math.Max(1, options.RowsPerBand);
        for (int y0 = 0; y0 < film.Height; y0 += rowsPerBand)
        {
            if (options.Cancellation.IsCancellationRequested) break;
            bands.RenderBand(y0, rowsPerBand, 0, spp, options.Threads, options.SerialPass2, stats);
            options.Progress?.Report(new RenderProgress(film.RowsDone, film.Height));
        }
    }
}
