using XPrimeRay.GpuBackend.Grin;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Transport;
using DeviceGordonMetric = XPrimeRay.RendererCore.Relativity.Gordon.GordonMetric<
    XPrimeRay.RendererCore.Fields.TableField<XPrimeRay.GpuBackend.Grin.DeviceFieldTable>,
    XPrimeRay.RendererCore.Relativity.Gordon.FlatVelocityField<XPrimeRay.GpuBackend.Kernels.ViewValues<XPrimeRay.RendererCore.Relativity.Gordon.FlatVelocityRegion>>,
    XPrimeRay.RendererCore.Transport.FlatFieldVolumes<XPrimeRay.GpuBackend.Kernels.ViewValues<XPrimeRay.RendererCore.Common.Aabb3>, XPrimeRay.GpuBackend.Kernels.ViewValues<double>>>;
using GordonIntegrator = XPrimeRay.RendererCore.Relativity.Geodesics.ScalarStateIntegrator<
    XPrimeRay.RendererCore.Integrators.DormandPrince5<XPrimeRay.RendererCore.Relativity.Geodesics.ScalarRayState4>>;

namespace XPrimeRay.GpuBackend.Gordon;

/// <summary>
/// Everything the Gordon-media Pass-1 kernel reads, passed by value as a kernel argument (its views point into the frame's
/// device buffers): the CPU's own <see cref="GeodesicTransport{TMetric, TIntegrator}"/> over the one
/// <see cref="GordonMetric{TIndex, TVelocity, TVolumes}"/>, instantiated on device tables (n from a
/// <see cref="TableField{TTable}"/> over <see cref="DeviceFieldTable"/>, v from a <see cref="FlatVelocityField{TRegions}"/>,
/// the media boxes as <see cref="FlatFieldVolumes{TBoxes, TCells}"/>), stepped by the SIMD-free form of the CPU's DOPRI5
/// (<see cref="ScalarStateIntegrator{TInner}"/> over <see cref="DormandPrince5{TState}"/>); the camera and which samples are traced.
/// </summary>
public struct GordonFrame
{
    public GeodesicTransport<DeviceGordonMetric, GordonIntegrator> Transport;
    public PinholeCamera Camera;
    public ulong Seed;
    /// <summary>Film width, the camera's samples per pixel (jitter on when &gt; 1), the band's first row and the samples traced per pixel.</summary>
    public int Width, SamplesPerPixel, Row0, Samples;
    /// <summary>A ray stops (<c>Stopped</c>) when it has emitted this many segments, as on the CPU.</summary>
    public int MaxSegmentsPerRay;
}
