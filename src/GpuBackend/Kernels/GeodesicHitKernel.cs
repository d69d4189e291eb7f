using ILGPU;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// Pass-1 and Pass-2 of one camera ray per thread for a metric scene with geometry: the geodesic of
/// <see cref="GeodesicKernel{TMetric, TIntegrator}"/> with each segment tested on the device as it is produced
/// (<see cref="DeviceHitSink{TStart}"/>), the ray stopped at its first hit. No chain is stored.
/// </summary>
public static class GeodesicHitKernel<TMetric, TIntegrator>
    where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
{
    /// <summary>Ray <paramref name="firstRay"/> + index (pixel = ray / Samples, sample = Sample0 + ray % Samples).</summary>
    public static void Trace(Index1D index, ArrayView<GeodesicFrame<TMetric, TIntegrator>> frame, DeviceGeometry geometry, DeviceRefinePolicy policy,
        ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits, long firstRay)
    {
        GeodesicFrame<TMetric, TIntegrator> f = frame[0];
        long ray = firstRay + index.X;
        int pixel = (int)(ray / f.Samples), sample = f.Sample0 + (int)(ray % f.Samples);
        var sink = new DeviceHitSink<GeodesicSegmentStart>(in geometry, policy, f.MaxSegmentsPerRay);
        outcomes[index] = RayOutcome.Of(GeodesicKernel<TMetric, TIntegrator>.TraceRay(in f, pixel % f.Width, pixel / f.Width, sample, ref sink));
        hits[index] = sink.Result;
    }
}
