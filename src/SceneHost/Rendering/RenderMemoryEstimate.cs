using System;
using System.Globalization;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Files;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// A lower bound on the memory a render allocates for its film, its outputs and (Legacy backend) its buffered ray
/// chains, computed before anything is allocated, so a request that cannot fit is refused with the number instead of
/// failing after minutes (or taking the machine down). The scene's own data (meshes, textures, acceleration
/// structures) is loaded before this check and not counted.
/// </summary>
/// <param name="FilmBytes">The film and its AOVs (<see cref="RendererCore.Film.FilmBuffer"/>).</param>
/// <param name="OutputBytes">Tone-mapped pixels and the encoded PNG(s) held in memory while the outputs are written.</param>
/// <param name="RayBufferBytes">Legacy only: every ray of the bands in flight buffered with at least one segment.</param>
/// <param name="Width">Film width.</param>
/// <param name="Height">Film height.</param>
/// <param name="SamplesPerCall">Samples per pixel traced in one batch (all of them, or one pass under a time budget).</param>
/// <param name="Legacy">Whether the Legacy backend buffers chains for a serial Pass-2.</param>
public readonly record struct RenderMemoryEstimate(long FilmBytes, long OutputBytes, long RayBufferBytes, int Width, int Height, int SamplesPerCall, bool Legacy)
{
    /// <summary>
    /// Bytes per film pixel: radiance (3 float), radiance sums (3 double), termination and universe (byte each), hit
    /// distance, frequency ratio (float each), normal (3 float), barycentrics (2 float), instance, steps, primitive,
    /// refinements and sample count (int each). Mirrors FilmBuffer's arrays (a test measures the real allocation); adaptive
    /// sampling adds its luminance sums (2 double), allocated only when a frame uses it.
    /// </summary>
    public const long FilmBytesPerPixel = 12 + 24 + 1 + 1 + 4 + 4 + 12 + 8 + 4 * 5;

    /// <summary>8-bit RGB (3 bytes) plus the PNG in memory, at most about 3 bytes per pixel twice (deflate stream, file).</summary>
    public const long PngBytesPerPixel = 3 + 2 * 3;

    /// <summary>Renders are refused above this fraction of the memory available to the process, leaving room for the scene.</summary>
    public const double AvailableFraction = 0.75;

    /// <summary>The estimate total.</summary>
    public long TotalBytes => FilmBytes + OutputBytes + RayBufferBytes;

    /// <summary>The estimate for a resolved configuration and request (backend, overlay, time budget).</summary>
    public static RenderMemoryEstimate Of(EffectiveConfig config, RenderRequest request)
    {
        var camera = config.Scene.Camera;
        long pixels = (long)camera.Width * camera.Height;
        bool legacy = request.Backend == BackendMode.Legacy;
        // The progressive (time-budget) path adds one sample pass per call; a complete render all samples at once.
        int samples = config.TimeBudgetSeconds is null ? Math.Max(1, camera.SamplesPerPixel) : 1;
        long rayBuffers = 0;
        if (legacy)
        {
            long perRay = 8 + Unsafe.SizeOf<TransportResult>() + Unsafe.SizeOf<RaySeg>() + Unsafe.SizeOf<RayState3>() + sizeof(int);
            long rays = SaturatingProduct(FrameTaskGraph.BandsInFlight, Math.Max(1, config.RowsPerBand), camera.Width, samples);
            rayBuffers = rays > long.MaxValue / perRay ? long.MaxValue / 4 : rays * perRay;
        }
        long outputs = pixels * PngBytesPerPixel * (request.OverlayPng is null ? 1 : 2);
        return new RenderMemoryEstimate(pixels * FilmBytesPerPixel, outputs, rayBuffers, camera.Width, camera.Height, samples, legacy);
    }

    /// <summary>
    /// Refuses the render when <see cref="TotalBytes"/> exceeds <paramref name="limitBytes"/> (default:
    /// <see cref="AvailableFraction"/> of the memory the runtime reports available: physical memory or the container's limit).
    /// </summary>
    /// <exception cref="UsageException">Too large; the message gives the numbers and what to lower.</exception>
    public void ThrowIfTooLarge(long? limitBytes = null)
    {
        long limit = limitBytes ?? (long)(GC.GetGCMemoryInfo().TotalAvailableMemoryBytes * AvailableFraction);
        if (TotalBytes <= limit) return;
        var inv = CultureInfo.InvariantCulture;
        string parts = string.Create(inv, $"film {Width}x{Height}: {ByteSize.Format(FilmBytes)}, outputs: {ByteSize.Format(OutputBytes)}")
            + (Legacy ? $", Legacy ray buffers ({SamplesPerCall} samples per ray batch): {ByteSize.Format(RayBufferBytes)}" : "");
        string fix = Legacy && RayBufferBytes > FilmBytes
            ? "use --backend core (it streams rays instead of buffering them) or lower --spp"
            : string.Create(inv, $"lower --width/--height (the film takes {FilmBytesPerPixel + PngBytesPerPixel} bytes per pixel)");
        throw new UsageException($"the render needs at least {ByteSize.Format(TotalBytes)} ({parts}) but only {ByteSize.Format(limit)} may be used; {fix}.");
    }

    private static long SaturatingProduct(params long[] factors)
    {
        long product = 1;
        foreach (long f in factors)
        {
            if (f != 0 && product > long.MaxValue / f) return long.MaxValue;
            product *= f;
        }
        return product;
    }
}
