using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// Everything the curved-medium kernels (Pass-1, and Pass-1 with Pass-2) read, passed by value as a kernel argument: the CPU's own
/// <see cref="GeodesicTransport{TMetric, TIntegrator}"/> over the one <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/>,
/// instantiated on device tables (n from a <see cref="TableField{TTable}"/> over <see cref="DeviceFieldTable"/>, velocity,
/// boxes and placement from a <see cref="FlatCurvedMedium{TBoxes, TRegions}"/>) with the background metric's own parameters,
/// stepped by the SIMD-free form of the scene's integrator; the camera and which samples are traced.
/// </summary>
public struct CurvedGordonFrame<TBackground, TIntegrator>
    where TBackground : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
{
    public GeodesicTransport<CurvedGordonMetric<TBackground, TableField<DeviceFieldTable>, FlatCurvedMedium<ViewValues<Aabb3>, ViewValues<FlatVelocityRegion>>>, TIntegrator> Transport;
    /// <summary>The transport's metric again, outside it: the launch reads it from here (see CurvedGordonKernel.TraceRay).</summary>
    public CurvedGordonMetric<TBackground, TableField<DeviceFieldTable>, FlatCurvedMedium<ViewValues<Aabb3>, ViewValues<FlatVelocityRegion>>> Metric;
    /// <summary>The transport's tetrad launch, camera tetrad (built on the host) and time direction, likewise outside it.</summary>
    public TetradLaunch Launch;
    public ObserverTetrad CameraTetrad;
    public int TimeDirection;
    public PinholeCamera Camera;
    public ulong Seed;
    /// <summary>Film width, the camera's samples per pixel (jitter on when &gt; 1), the band's first row and the samples traced per pixel.</summary>
    public int Width, SamplesPerPixel, Row0, Samples;
    /// <summary>A ray stops (<c>Stopped</c>) when it has emitted this many segments, as on the CPU.</summary>
    public int MaxSegmentsPerRay;
}
