using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// The whole sky on one film: film x runs over longitude φ ∈ [−π, π) (0 at the film's centre column, looking forward;
/// positive towards right), film y over latitude λ ∈ [π/2, −π/2] from top to bottom. The direction is
/// forward cos λ cos φ + right cos λ sin φ + up sin λ — the all-sky view of lensing work. A 2:1 film has square pixels in
/// angle at the equator.
/// </summary>
public readonly struct EquirectangularCamera : ICameraModelProvider
{
    private readonly CameraFrame _frame;

    public int Width { get; }
    public int Height { get; }

    public EquirectangularCamera(Affine3 worldFromCamera, int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), "Film size must be positive.");
        _frame = new CameraFrame(worldFromCamera);
        Width = width; Height = height;
    }

    public bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray)
    {
        double phi = 2 * Math.PI * (filmX / Width - 0.5);
        double lambda = Math.PI * (0.5 - filmY / Height);
        double c = Math.Cos(lambda);
        ray = new RayState3(_frame.Origin, _frame.ToWorld(c * Math.Sin(phi), Math.Sin(lambda), c * Math.Cos(phi)));
        return true;
    }
}
