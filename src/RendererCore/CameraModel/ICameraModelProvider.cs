using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// Initial ray states for film points (charter §13.5): the one seam through which every backend and tier turns film
/// samples into scene rays. Implemented by structs for the hot path. A curved-spacetime transport launches the returned
/// world ray through the observer tetrad at its origin (<see cref="TetradLaunch"/>), so a model written for
/// flat space needs nothing else to work in a metric.
/// </summary>
public interface ICameraModelProvider
{
    int Width { get; }
    int Height { get; }

    /// <summary>
    /// The ray through film point (<paramref name="filmX"/>, <paramref name="filmY"/>) in pixel units from the top-left
    /// corner (pixel (i, j) covers [i, i + 1) × [j, j + 1)), through lens point (<paramref name="lensU"/>,
    /// <paramref name="lensV"/>) ∈ [0, 1)² for models with an aperture. False where the film point sees nothing
    /// (outside a fisheye's image circle).
    /// </summary>
    bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray);
}
