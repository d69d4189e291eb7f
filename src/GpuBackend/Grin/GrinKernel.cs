using ILGPU;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// Pass-1 of a GRIN (Tier-0) scene, one camera ray per kernel thread: the camera ray (the CPU's jitter), then the CPU's own
/// <see cref="GrinTransport"/> (fields, integrator, step control, index jumps, envelope bounds) over the frame's device
/// buffers, recording the segment chain for the host's Pass-2 (of the rays the device Pass-2 routed there). A thread's result depends only on its ray, never on the
/// launch's grouping or batching.
/// </summary>
public static class GrinKernel<TIntegrator> where TIntegrator : unmanaged, IIntegrator<GrinState>
{
    /// <summary>
    /// Thread <c>index</c> traces band ray <c>rays[index]</c> (pixel = ray / Samples within the band, sample = ray % Samples)
    /// into slots [index·slots, (index + 1)·slots) of <paramref name="chains"/> and its result into <paramref name="results"/>.
    /// </summary>
    public static void Trace(Index1D index, GrinFrame frame, ArrayView<int> rays, DeviceChains<RayState3> chains, int slots, ArrayView<GrinOutcome> results)
    {
        int ray = rays[index];
        int pixel = ray / frame.Samples, sample = ray % frame.Samples;
        var sink = new DeviceChainSink<RayState3>(in chains, (long)index.X * slots, slots, frame.MaxSegmentsPerRay);
        results[index] = GrinOutcome.Of(TraceRay(in frame, pixel % frame.Width, frame.Row0 + pixel / frame.Width, sample, ref sink));
    }

    /// <summary>One camera ray of pixel (<paramref name="px"/>, <paramref name="py"/>), sample <paramref name="sample"/>.</summary>
    public static TransportResult TraceRay<TSink>(in GrinFrame f, int px, int py, int sample, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<RayState3>
    {
        RayState3 start = CameraRays.Of(in f.Camera, f.Seed, f.SamplesPerPixel, px, py, sample);
        TIntegrator integrator = default;
        TransportSettings settings = f.Settings.ToSettings();
        return GrinTransport.Advance(in f.Field, ref integrator, start, in settings, in f.Volumes, ref sink, ref sink);
    }
}
