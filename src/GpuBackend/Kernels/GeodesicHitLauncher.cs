using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// <see cref="GeodesicHitKernel{TMetric, TIntegrator}.Trace"/> of one metric × integrator (compiled once per device) over the
/// band that starts at ray <see cref="FirstRay"/>, against the frame's device geometry; the frame is uploaded once.
/// </summary>
internal sealed class GeodesicHitLauncher<TMetric, TIntegrator> : IHitLauncher<GeodesicSegmentStart, RayOutcome>, IDisposable
    where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
{
    private delegate void TraceKernel(Index1D index, ArrayView<GeodesicFrame<TMetric, TIntegrator>> frame, DeviceGeometry geometry, DeviceRefinePolicy policy,
        ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits, long firstRay);

    private readonly GpuDevice _device;
    private readonly MemoryBuffer1D<GeodesicFrame<TMetric, TIntegrator>, Stride1D.Dense> _frame;
    private readonly DeviceGeometry _geometry;
    private readonly DeviceRefinePolicy _policy;

    public GeodesicHitLauncher(GpuDevice device, GeodesicFrame<TMetric, TIntegrator> frame, DeviceGeometry geometry, DeviceRefinePolicy policy)
    {
        _device = device;
        _frame = device.Accelerator.Allocate1D(new[] { frame });
        _geometry = geometry;
        _policy = policy;
    }

    public long FirstRay { get; set; }

    public Accelerator Accelerator => _device.Accelerator;

    public void Launch(int rays, ArrayView<RayOutcome> outcomes, ArrayView<DeviceHit<GeodesicSegmentStart>> hits)
    {
        var kernel = (TraceKernel)_device.Kernels.GetOrAdd(typeof(TraceKernel), _ =>
        {
            var k = _device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, ArrayView<GeodesicFrame<TMetric, TIntegrator>>, DeviceGeometry, DeviceRefinePolicy,
                ArrayView<RayOutcome>, ArrayView<DeviceHit<GeodesicSegmentStart>>, long>(GeodesicHitKernel<TMetric, TIntegrator>.Trace);
            return new TraceKernel((i, f, g, p, o, h, first) => k(i, f, g, p, o, h, first));
        });
        kernel(rays, _frame.View, _geometry, _policy, outcomes, hits, FirstRay);
        _device.Accelerator.Synchronize();
    }

    public void Dispose() => _frame.Dispose();
}
