using ILGPU;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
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

    /// <summary>One camera ray of pixel (<paramref name="px"/>, <paramref name="py"/>), sample <paramref name="sample"/>.</summary>
    public static GeodesicResult TraceRay(in GeodesicFrame<TMetric, TIntegrator> f, int px, int py, int sample)
    {
        RayState3 start = CameraRays.Of(in f.Camera, f.Seed, f.SamplesPerPixel, px, py, sample);
        RayState4 launch = f.Transport.LaunchFromCamera(start.Direction, out double observerFrequency);
        var sink = new SegmentCap(f.MaxSegmentsPerRay);
        return f.Transport.Advance(in launch, ref sink, start.PathLength, observerFrequency);
    }

    /// <summary>Declines the segment that reaches the cap, as the CPU's streaming recorder does.</summary>
    private struct SegmentCap(int cap) : ISegmentSink
    {
        private int _count;

        public bool Accept(in RaySeg segment) => ++_count < cap;
    }
}
