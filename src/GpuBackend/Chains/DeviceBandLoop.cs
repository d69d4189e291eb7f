using System;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// The band loop of every renderer whose rays are traced by a kernel against geometry: launch a band of rows on the device
/// (Pass-1 and Pass-2 in the hit kernel; the chains of the rays it routes to the host), hand the band to the CPU's deferred
/// <see cref="BandRenderer{TTransport, TStart, TGeometry}"/> for the routed rays' Pass-2 and every ray's shading on the host,
/// count the split (<see cref="RenderStats.AddPass2Split"/>), report progress. <c>setRow0</c> points the launchers' frames at
/// a band's first row before the band is traced; a band holds samples <c>sample0</c> … <c>sample0 + spp − 1</c> of each pixel.
/// </summary>
internal static class DeviceBandLoop
{
    /// <summary>Renders every band of <paramref name="film"/> (or stops between bands when the render is cancelled).</summary>
    public static void Run<TTransport, TStart, TOutcome, THits, TChains>(BandRenderer<TTransport, TStart, BVHGeometryQueryProvider> bands,
        DeviceHitSource<TStart, TOutcome, THits, TChains> source, Action<int> setRow0, FilmBuffer film, int sample0, int spp, int rowsPerBand,
        RenderOptions options, RenderStats stats)
        where TTransport : struct, IRayTransport<TStart>
        where TStart : unmanaged
        where TOutcome : unmanaged, IChainOutcome
        where THits : IHitLauncher<TStart, TOutcome>
        where TChains : IChainLauncher<TStart, TOutcome>
    {
        int raysPerRow = film.Width * spp;
        for (int y0 = 0; y0 < film.Height; y0 += rowsPerBand)
        {
            if (options.Cancellation.IsCancellationRequested) break;
            int rows = Math.Min(rowsPerBand, film.Height - y0);
            setRow0(y0);
            using (new PerfScope(stats, "trace")) source.Trace(y0, rows * raysPerRow);
            bands.Pass1FromSearched(0, y0, rows, sample0, spp, ref source);
            bands.Pass2(0, options.Threads, false, stats);
            stats.AddPass2Split(source.DeviceRays, source.HostRays);
            options.Progress?.Report(new RenderProgress(film.RowsDone, film.Height));
        }
    }
}
