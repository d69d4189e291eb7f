using ILGPU;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// Pass-1 and Pass-2 of one camera ray per kernel thread for a metric scene without geometry: the camera ray (same jitter
/// as the CPU's band renderer), the launch through the camera's observer tetrad, and the CPU's own
/// <see cref="GeodesicTransport{TMetric, TIntegrator}"/> (metric, integrator, step control, disk crossing, envelope) run to
/// its end. With no geometry Pass-2 tests nothing, so each segment only counts against the segment cap.
/// A thread's result depends only on its ray index, never on the launch's grouping or batching.
/// </summary>
public static class GeodesicKernel<TMetric, TIntegrator>
    where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
{
    /// <summary>Ray <paramref name="firstRay"/> + index: pixel = ray / Samples, sample = Sample0 + ray % Samples.</summary>
    public static void Trace(Index1D index, ArrayView<GeodesicFrame<TMetric, TIntegrator>> frame, ArrayView<RayOutcome> outcomes, long firstRay)
    {
        GeodesicFrame<TMetric, TIntegrator> f = frame[0];
        long ray = firstRay + index.X;
        int pixel = (int)(ray / f.Samples), sample = f.Sample0 + (int)(ray % f.Samples);
        outcomes[index] = RayOutcome.Of(TraceRay(in f, pixel % f.Width, pixel / f.Width, sample));
    }

    /// <summary>
    /// As <see cref="Trace"/> for a scene with geometry: thread <c>index</c> traces band ray <c>firstRay + rays[index]</c>
    /// and records its chain into slots [index·slots, (index + 1)·slots) of <paramref name="chains"/> for the host's Pass-2.
    /// </summary>
    public static void TraceChains(Index1D index, ArrayView<GeodesicFrame<TMetric, TIntegrator>> frame, ArrayView<int> rays,
        DeviceChains<GeodesicSegmentStart> chains, int slots, ArrayView<RayOutcome> outcomes, long firstRay)
    {
        GeodesicFrame<TMetric, TIntegrator> f = frame[0];
        long ray = firstRay + rays[index];
        int pixel = (int)(ray / f.Samples), sample = f.Sample0 + (int)(ray % f.Samples);
        var sink = new DeviceChainSink<GeodesicSegmentStart>(in chains, (long)index.X * slots, slots, f.MaxSegmentsPerRay);
        outcomes[index] = RayOutcome.Of(TraceRay(in f, pixel % f.Width, pixel / f.Width, sample, ref sink));
    }

    /// <summary>One camera ray of pixel (<paramref name="px"/>, <paramref name="py"/>), sample <paramref name="sample"/>.</summary>
    public static GeodesicResult TraceRay(in GeodesicFrame<TMetric, TIntegrator> f, int px, int py, int sample)
    {
        var sink = new SegmentCap(f.MaxSegmentsPerRay);
        return TraceRay(in f, px, py, sample, ref sink);
    }

    /// <summary>As above into <paramref name="sink"/>, which also receives each segment's start state.</summary>
    public static GeodesicResult TraceRay<TSink>(in GeodesicFrame<TMetric, TIntegrator> f, int px, int py, int sample, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        RayState3 start = CameraRays.Of(in f.Camera, f.Seed, f.SamplesPerPixel, px, py, sample);
        RayState4 launch = f.Transport.LaunchFromCamera(start.Direction, out double observerFrequency);
        return f.Transport.Advance(in launch, ref sink, ref sink, start.PathLength, observerFrequency);
    }

    /// <summary>Declines the segment that reaches the cap, as the CPU's streaming recorder does.</summary>
    private struct SegmentCap(int cap) : ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        private int _count;

        public bool Accept(in RaySeg segment) => ++_count < cap;

        public readonly void SegmentStart(in GeodesicSegmentStart start, int steps) { }
    }
}
