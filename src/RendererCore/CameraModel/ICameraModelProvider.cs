using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>Initial ray states for film pixels (charter §13.5). Implemented by structs for the hot path.</summary>
public interface ICameraModelProvider
{
    int Width { get; }
    int Height { get; }

    /// <summary>
    /// The ray through film point (px + u, py + v), with (u, v) ∈ [0, 1)² the sub-pixel offset; pixel (0, 0) is top-left.
    /// </summary>
    RayState3 GenerateRay(int px, int py, double u, double v);
}
