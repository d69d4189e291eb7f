using System;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// The band loop of every renderer whose Pass-1 is a kernel: launch a band of rows on the device, hand its chains to the
/// CPU's deferred <see cref="BandRenderer{TTransport, TStart, TGeometry}"/> for Pass-2 on the host, report progress.
/// <c>setRow0</c> points the launcher's frame at a band's first row before the band is traced; a band holds samples
/// <c>sample0</c> … <c>sample0 + spp − 1</c> of each pixel.
/// </summary>
internal static class DeviceBandLoop
{
    /// <summary>Renders every band of <paramref name="film"/> (or stops between bands when the render is cancelled).</summary>
    public static void Run<TTransport, TStart, TOutcome, TLauncher>(BandRenderer<TTransport, TStart, BVHGeometryQueryProvider> bands,
        DeviceChainSource<TStart, TOutcome, TLauncher> chains, Action<int> setRow0, FilmBuffer film, int sample0, int spp, int rowsPerBand,
        RenderOptions options, RenderStats stats)
        where TTransport : struct, IRayTransport<TStart>
        where TStart : unmanaged
        where TOutcome : unmanaged, IChainOutcome
        where TLauncher : IChainLauncher<TStart, TOutcome>
    {
        int raysPerRow = film.Width * spp;
        for (int y0 = 0; y0 < film.Height; y0 += rowsPerBand)
        {
            if (options.Cancellation.IsCancellationRequested) break;
            int rows = Math.Min(rowsPerBand, film.Height - y0);
            setRow0(y0);
            using (new PerfScope(stats, "trace")) chains.Trace(y0, rows * raysPerRow);
            bands.Pass1From(0, y0, rows, sample0, spp, ref chains);
            bands.Pass2(0, options.Threads, false, stats);
            options.Progress?.Report(new RenderProgress(film.RowsDone, film.Height));
        }
    }
}
