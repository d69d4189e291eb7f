using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.GpuBackend.Devices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// <see cref="GeodesicKernel{TMetric, TIntegrator}.TraceChains"/> of one metric × integrator (compiled once per device) over
/// the band that starts at ray <see cref="FirstRay"/>; the frame is uploaded once, as a one-element buffer.
/// </summary>
internal sealed class GeodesicChainLauncher<TMetric, TIntegrator> : IChainLauncher<GeodesicSegmentStart, RayOutcome>, IDisposable
    where TMetric : unmanaged, IMetricField where TIntegrator : unmanaged, IIntegrator<RayState4>
{
    private delegate void TraceKernel(Index1D index, ArrayView<GeodesicFrame<TMetric, TIntegrator>> frame, ArrayView<int> rays,
        DeviceChains<GeodesicSegmentStart> chains, int slots, ArrayView<RayOutcome> outcomes, long firstRay);

    private readonly GpuDevice _device;
    private readonly MemoryBuffer1D<GeodesicFrame<TMetric, TIntegrator>, Stride1D.Dense> _frame;

    public GeodesicChainLauncher(GpuDevice device, GeodesicFrame<TMetric, TIntegrator> frame)
    {
        _device = device;
        _frame = device.Accelerator.Allocate1D(new[] { frame });
    }

    public long FirstRay { get; set; }

    public Accelerator Accelerator => _device.Accelerator;

    public void Launch(ArrayView<int> rays, int slots, DeviceChains<GeodesicSegmentStart> chains, ArrayView<RayOutcome> outcomes)
    {
        var kernel = (TraceKernel)_device.Kernels.GetOrAdd(typeof(TraceKernel), _ =>
        {
            var k = _device.Accelerator.LoadAutoGroupedStreamKernel<Index1D, ArrayView<GeodesicFrame<TMetric, TIntegrator>>, ArrayView<int>,
                DeviceChains<GeodesicSegmentStart>, int, ArrayView<RayOutcome>, long>(GeodesicKernel<TMetric, TIntegrator>.TraceChains);
            return new TraceKernel((i, f, r, c, s, o, first) => k(i, f, r, c, s, o, first));
        });
        kernel((int)rays.Length, _frame.View, rays, chains, slots, outcomes, FirstRay);
        _device.Accelerator.Synchronize();
    }

    public void Dispose() => _frame.Dispose();
}
