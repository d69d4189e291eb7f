using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>The camera ray of a pixel sample in a kernel, as the CPU's band renderer makes it (pinhole, box filter).</summary>
public static class CameraRays
{
    /// <summary>
    /// The film point the CPU's BandRenderer uses: the pixel centre plus, with several samples, the low-discrepancy
    /// offset through the box filter of radius ½ (the only filter GpuSceneSupport lets through), in the same arithmetic;
    /// the box filter's weight is always +1. A pinhole always has a ray.
    /// </summary>
    public static RayState3 Of(in PinholeCamera camera, ulong seed, int samplesPerPixel, int px, int py, int sample)
    {
        double filmX = px + 0.5, filmY = py + 0.5;
        if (samplesPerPixel > 1)
        {
            (double u, double v, _, _) = SampleSequence.Sample(px, py, sample, seed);
            filmX += (u - 0.5) * 2 * 0.5;
            filmY += (v - 0.5) * 2 * 0.5;
        }
        camera.TryGenerateRay(filmX, filmY, 0.5, 0.5, out RayState3 start);
        return start;
    }
}
