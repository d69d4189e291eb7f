using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// Parallel rays along forward, starting on a window in the camera's right–up plane centred on its origin:
/// <c>viewHeight</c> world units tall, as wide as the film's aspect makes it (Godot's orthogonal projection with
/// keep-height). In a metric each ray is launched through the observer frame at its own start point.
/// </summary>
public readonly struct OrthographicCamera : ICameraModelProvider
{
    private readonly CameraFrame _frame;
    private readonly double _halfHeight, _aspect;

    public int Width { get; }
    public int Height { get; }

    /// <exception cref="ArgumentOutOfRangeException">Film size or view height not positive.</exception>
    public OrthographicCamera(Affine3 worldFromCamera, double viewHeight, int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), "Film size must be positive.");
        if (!(viewHeight > 0)) throw new ArgumentOutOfRangeException(nameof(viewHeight), viewHeight, "The view height must be positive.");
        _frame = new CameraFrame(worldFromCamera);
        _halfHeight = viewHeight / 2;
        _aspect = (double)width / height;
        Width = width; Height = height;
    }

    public bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray)
    {
        double sx = (2 * filmX / Width - 1) * _halfHeight * _aspect;
        double sy = (1 - 2 * filmY / Height) * _halfHeight;
        ray = new RayState3(_frame.Origin + _frame.ToWorld(sx, sy, 0), _frame.Forward);
        return true;
    }
}
