using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// Pass-1 of a Gordon-media scene (<c>transportModel GordonGeodesic</c>), one camera ray per kernel thread: the camera ray
/// (the CPU's jitter), its null launch in the Cartesian chart, then the CPU's own
/// <see cref="GeodesicTransport{TMetric, TIntegrator}"/> (metric, DOPRI5, step control, straight runs between media boxes,
/// envelope bounds) over the frame's device buffers, recording the segment chain for the host's Pass-2 (<see cref="Trace"/>, for
/// the rays the device Pass-2 routes there) or testing each segment on the device (<see cref="TraceHits"/>). A thread's result
/// depends only on its ray, never on the launch's grouping or batching.
/// </summary>
public static class GordonKernel
{
    /// <summary>A launch of <see cref="Trace"/> over <c>index</c> threads (asynchronous: synchronize the accelerator before reading).</summary>
    public delegate void Launch(Index1D index, GordonFrame frame, ArrayView<int> rays, DeviceChains<GeodesicSegmentStart> chains, int slots,
        ArrayView<RayOutcome> outcomes);

    /// <summary><see cref="Trace"/> compiled for <paramref name="device"/> (once per device; ILGPU's compile is the slow part of a small frame).</summary>
    public static Launch On(GpuDevice device) => (Launch)device.Kernels.GetOrAdd(typeof(GordonKernel), _ =>
    {
        var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, GordonFrame, ArrayView<int>, DeviceChains<GeodesicSegmentStart>, int,
            ArrayView<RayOutcome>>(Trace);
        return new Launch((i, f, r, c, s, o) => k(i, f, r, c, s, o));
    });

    /// <summary>
    /// Thread <c>index</c> traces band ray <c>rays[index]</c> (pixel = ray / Samples within the band, sample = ray % Samples)
    /// into slots [index·slots, (index + 1)·slots) of <paramref name="chains"/> and its result into <paramref name="outcomes"/>.
    /// </summary>
    public static void Trace(Index1D index, GordonFrame frame, ArrayView<int> rays, DeviceChains<GeodesicSegmentStart> chains, int slots,
        ArrayView<RayOutcome> outcomes)
    {
        int ray = rays[index];
        int pixel = ray / frame.Samples, sample = ray % frame.Samples;
        var sink = new DeviceChainSink<GeodesicSegmentStart>(in chains, (long)index.X * slots, slots, frame.MaxSegmentsPerRay);
        outcomes[index] = RayOutcome.Of(TraceRay(in frame, pixel % frame.Width, frame.Row0 + pixel / frame.Width, sample, ref sink));
    }

    /// <summary>A launch of <see cref="TraceHits"/> over <c>index</c> threads (asynchronous: synchronize the accelerator before reading).</summary>
    public delegate void HitLaunch(Index1D index, GordonFrame frame, DeviceGeometry geometry, DeviceRefinePolicy policy, ArrayView<RayOutcome> outcomes,
        ArrayView<DeviceHit<GeodesicSegmentStart>> hits);

    /// <summary><see cref="TraceHits"/> compiled for <paramref name="device"/> (once per device).</summary>
    public static HitLaunch HitsOn(GpuDevice device) => (HitLaunch)device.Kernels.GetOrAdd(typeof(HitLaunch), _ =>
    {
        var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, GordonFrame, DeviceGeometry, DeviceRefinePolicy, ArrayView<RayOutcome>,
            ArrayView<DeviceHit<GeodesicSegmentStart>>>(TraceHits);
        return new HitLaunch((i, f, g, p, o, h) => k(i, f, g, p, o, h));
    });

    /// <summary>
    /// Pass-1 and Pass-2 of band ray <c>index</c> (pixel = index / Samples within the band, sample = index % Samples): the ray of
    /// <see cref="Trace"/> with each segment tested against <paramref name="geometry"/> as it is produced
    /// (<see cref="DeviceHitSink{TStart}"/>), stopped at its first hit or where the host must refine. No chain is stored.
    /// </summary>
    public static void TraceHits(Index1D index, GordonFrame frame, DeviceGeometry geometry, DeviceRefinePolicy policy, ArrayView<RayOutcome> outcomes,
        ArrayView<DeviceHit<GeodesicSegmentStart>> hits)
    {
        int pixel = index / frame.Samples, sample = index % frame.Samples;
        var sink = new DeviceHitSink<GeodesicSegmentStart>(in geometry, policy, frame.MaxSegmentsPerRay);
        outcomes[index] = RayOutcome.Of(TraceRay(in frame, pixel % frame.Width, frame.Row0 + pixel / frame.Width, sample, ref sink));
        hits[index] = sink.Result;
    }

    /// <summary>
    /// One camera ray of pixel (<paramref name="px"/>, <paramref name="py"/>), sample <paramref name="sample"/>: what the CPU's
    /// <c>AdvanceScene</c> does for a transport without a tetrad launch, minus its chart check (the frame builder made it).
    /// </summary>
    public static GeodesicResult TraceRay<TSink>(in GordonFrame f, int px, int py, int sample, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        RayState3 start = CameraRays.Of(in f.Camera, f.Seed, f.SamplesPerPixel, px, py, sample);
        RayState4 launch = f.Transport.LaunchCartesian(in start);
        return f.Transport.Advance(in launch, ref sink, ref sink, start.PathLength);
    }
}
