using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// One-shot frames (charter §10–§11): every band, every sample, as fast as the machine allows. Interactive
/// hosts use <c>Scheduler.FrameOrchestrator</c>, which renders the same bands under budgets.
/// </summary>
public static class FrameRenderer
{
    /// <summary>Renders the snapshot's camera view with the transport its render settings select.</summary>
    public static FilmBuffer Render(SceneSnapshot snapshot, RenderOptions options, RenderStats stats)
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        TransportSelector.Run(snapshot, new OneShot(snapshot, options, stats, film));
        return film;
    }

    /// <summary>Renders with an explicit transport (tests, custom tiers).</summary>
    public static FilmBuffer Render<TTransport>(SceneSnapshot snapshot, in TTransport transport, RenderOptions options, RenderStats stats)
        where TTransport : struct, IRayTransport
    {
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        new OneShot(snapshot, options, stats, film).Run(transport);
        return film;
    }

    private sealed class OneShot : ITransportConsumer
    {
        private readonly SceneSnapshot _snapshot;
        private readonly RenderOptions _options;
        private readonly RenderStats _stats;
        private readonly FilmBuffer _film;

        public OneShot(SceneSnapshot snapshot, RenderOptions options, RenderStats stats, FilmBuffer film)
        {
            _snapshot = snapshot; _options = options; _stats = stats; _film = film;
        }

        public void Run<TTransport>(TTransport transport) where TTransport : struct, IRayTransport
        {
            var bands = new BandRenderer<TTransport, AnalyticGeometryQuery>(_snapshot, transport,
                new AnalyticGeometryQuery(_snapshot), _film, _options.MaxSegmentsPerRay) { Overlay = _options.Overlay };
            int spp = System.Math.Max(1, _snapshot.Camera.SamplesPerPixel);
            int rowsPerBand = System.Math.Max(1, _options.RowsPerBand);
            for (int y0 = 0; y0 < _film.Height; y0 += rowsPerBand)
            {
                if (_options.Cancellation.IsCancellationRequested) break;
                bands.RenderBand(y0, rowsPerBand, 0, spp, _options.Threads, _options.SerialPass2, _stats);
                _options.Progress?.Report(new RenderProgress(_film.RowsDone, _film.Height));
            }
        }
    }
}
