using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// Everything the GRIN Pass-1 kernel reads, passed by value as a kernel argument (its views point into the frame's device
/// buffers): the fields as a <see cref="TableField{TTable}"/> over device buffers, their volumes and curvature grid, the
/// CPU's own <see cref="TransportSettings"/> (as <see cref="GrinSettings"/>), the camera and which samples are traced.
/// </summary>
public struct GrinFrame
{
    public TableField<DeviceFieldTable> Field;
    public FlatFieldVolumes<ViewValues<Aabb3>, ViewValues<double>> Volumes;
    public GrinSettings Settings;
    public PinholeCamera Camera;
    public ulong Seed;
    /// <summary>Film width, the camera's samples per pixel (jitter on when &gt; 1), the band's first row and the samples traced per pixel.</summary>
    public int Width, SamplesPerPixel, Row0, Samples;
    /// <summary>A ray stops (<c>Stopped</c>) when it has emitted this many segments, as on the CPU.</summary>
    public int MaxSegmentsPerRay;
}
