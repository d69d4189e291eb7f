using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// Pass-1 and Pass-2 of a scene whose GRIN media sit on its metric (a curved Gordon medium), one camera ray per kernel thread: the
/// camera ray (the CPU's jitter), its launch through the camera's observer tetrad, and the CPU's own
/// <see cref="GeodesicTransport{TMetric, TIntegrator}"/> over the device instance of the one curved Gordon metric, recording
/// the segment chain for the host's Pass-2 (<see cref="Trace"/>, for the rays the device Pass-2 routes there) or testing each
/// segment on the device (<see cref="TraceHits"/>). A thread's result depends only on its ray, never on the launch's grouping.
/// </summary>
public static class CurvedGordonKernel<TBackground, TIntegrator>
    where TBackground : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
{
    /// <summary>A launch of <see cref="Trace"/> over <c>index</c> threads (asynchronous: synchronize the accelerator before reading).</summary>
    public delegate void Launch(Index1D index, CurvedGordonFrame<TBackground, TIntegrator> frame, ArrayView<int> rays,
        DeviceChains<GeodesicSegmentStart> chains, int slots, ArrayView<RayOutcome> outcomes);

    /// <summary><see cref="Trace"/> compiled for <paramref name="device"/> (once per device and type pair).</summary>
    public static Launch On(GpuDevice device) => (Launch)device.Kernels.GetOrAdd(typeof(CurvedGordonFrame<TBackground, TIntegrator>), _ =>
    {
        var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, CurvedGordonFrame<TBackground, TIntegrator>, ArrayView<int>,
            DeviceChains<GeodesicSegmentStart>, int, ArrayView<RayOutcome>>(Trace);
        return new Launch((i, f, r, c, s, o) => k(i, f, r, c, s, o));
    });

    /// <summary>Thread <c>index</c> traces band ray <c>rays[index]</c> into its slots of <paramref name="chains"/> and its result into <paramref name="outcomes"/>.</summary>
    public static void Trace(Index1D index, CurvedGordonFrame<TBackground, TIntegrator> frame, ArrayView<int> rays,
        DeviceChains<GeodesicSegmentStart> chains, int slots, ArrayView<RayOutcome> outcomes)
    {
        // A local copy: ILGPU's compiler fails on the address of the camera tetrad's fixed-buffer vectors inside a kernel parameter.
        CurvedGordonFrame<TBackground, TIntegrator> f = frame;
        int ray = rays[index];
        int pixel = ray / f.Samples, sample = ray % f.Samples;
        var sink = new DeviceChainSink<GeodesicSegmentStart>(in chains, (long)index.X * slots, slots, f.MaxSegmentsPerRay);
        outcomes[index] = RayOutcome.Of(TraceRay(in f, pixel % f.Width, f.Row0 + pixel / f.Width, sample, ref sink));
    }

    /// <summary>A launch of <see cref="TraceHits"/> over <c>index</c> threads (asynchronous: synchronize the accelerator before reading).</summary>
    public delegate void HitLaunch(Index1D index, CurvedGordonFrame<TBackground, TIntegrator> frame, DeviceGeometry geometry, DeviceRefinePolicy policy,
        ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits);

    /// <summary><see cref="TraceHits"/> compiled for <paramref name="device"/> (once per device and type pair).</summary>
    public static HitLaunch HitsOn(GpuDevice device) => (HitLaunch)device.Kernels.GetOrAdd(typeof(HitLaunch), _ =>
    {
        var k = device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, CurvedGordonFrame<TBackground, TIntegrator>, DeviceGeometry, DeviceRefinePolicy,
            ArrayView<RayOutcome>, ArrayView<DeviceHit<GeodesicSegmentStart>>>(TraceHits);
        return new HitLaunch((i, f, g, p, o, h) => k(i, f, g, p, o, h));
    });

    /// <summary>
    /// Pass-1 and Pass-2 of band ray <c>index</c> (pixel = index / Samples within the band, sample = index % Samples): the ray of
    /// <see cref="Trace"/> with each segment tested against <paramref name="geometry"/> as it is produced
    /// (<see cref="DeviceHitSink{TStart}"/>), stopped at its first hit or where the host must refine. No chain is stored.
    /// </summary>
    public static void TraceHits(Index1D index, CurvedGordonFrame<TBackground, TIntegrator> frame, DeviceGeometry geometry, DeviceRefinePolicy policy,
        ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits)
    {
        CurvedGordonFrame<TBackground, TIntegrator> f = frame; // see Trace
        int pixel = index / f.Samples, sample = index % f.Samples;
        var sink = new DeviceHitSink<GeodesicSegmentStart>(in geometry, policy, f.MaxSegmentsPerRay);
        outcomes[index] = RayOutcome.Of(TraceRay(in f, pixel % f.Width, f.Row0 + pixel / f.Width, sample, ref sink));
        hits[index] = sink.Result;
    }

    /// <summary>One camera ray of pixel (<paramref name="px"/>, <paramref name="py"/>), sample <paramref name="sample"/>, as the CPU's <c>AdvanceScene</c> from the camera.</summary>
    public static GeodesicResult TraceRay<TSink>(in CurvedGordonFrame<TBackground, TIntegrator> f, int px, int py, int sample, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        RayState3 start = CameraRays.Of(in f.Camera, f.Seed, f.SamplesPerPixel, px, py, sample);
        // GeodesicTransport.LaunchFromCamera's arithmetic, with the metric and camera tetrad read from the frame: ILGPU 1.5.3 throws
        // in LowerStructures (CPU accelerator) when a metric holding device views is called through the transport's own field there,
        // and in the PTX backend's PointerAlignments when the tetrad is copied out of the transport through its property.
        ObserverTetrad tetrad = f.CameraTetrad;
        var launch = new RayState4(in tetrad.Position, tetrad.Momentum(f.Launch.ToLocal(start.Direction), f.TimeDirection));
        f.Metric.Metric(in launch.X, out Metric4 g);
        double observerFrequency = g.Dot(in launch.K, in tetrad.U);
        return f.Transport.Advance(in launch, ref sink, ref sink, start.PathLength, observerFrequency);
    }
}
