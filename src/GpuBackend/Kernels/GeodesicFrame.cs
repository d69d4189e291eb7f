using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// Everything a geodesic kernel reads, flattened into one blittable struct (uploaded as a one-element buffer): the
/// transport (metric parameters, step settings, the camera's observer tetrad, disk, placement), the camera, and which
/// samples this frame adds.
/// </summary>
public struct GeodesicFrame<TMetric, TIntegrator>
    where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
{
    public GeodesicTransport<TMetric, TIntegrator> Transport;
    public PinholeCamera Camera;
    public ulong Seed;
    /// <summary>Film width, the camera's samples per pixel (jitter on when &gt; 1), the first sample and how many are traced.</summary>
    public int Width, SamplesPerPixel, Sample0, Samples;
    /// <summary>A ray stops (<c>Stopped</c>) when it has emitted this many segments, as on the CPU.</summary>
    public int MaxSegmentsPerRay;
}
