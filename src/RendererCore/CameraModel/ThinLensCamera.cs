using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// A thin lens of diameter <c>aperture</c> in the camera's right–up plane, focused on the plane at
/// <c>focusDistance</c> along forward: the ray of a film point starts on the lens and passes through the point where
/// the pinhole ray of that film point meets the focal plane. So the focal plane is sharp and a point at depth z is
/// spread over a disk of diameter aperture·|z − focusDistance|/focusDistance on its own plane (the circle of confusion).
/// </summary>
public readonly struct ThinLensCamera : ICameraModelProvider
{
    private readonly PinholeCamera _pinhole;
    private readonly CameraFrame _frame;
    private readonly double _lensRadius, _focusDistance;

    public int Width => _pinhole.Width;
    public int Height => _pinhole.Height;

    /// <exception cref="ArgumentOutOfRangeException">Aperture negative or focus distance not positive.</exception>
    public ThinLensCamera(Affine3 worldFromCamera, double fovYDegrees, int width, int height, double aperture, double focusDistance)
    {
        if (!(aperture >= 0)) throw new ArgumentOutOfRangeException(nameof(aperture), aperture, "The aperture diameter must be 0 or more.");
        if (!(focusDistance > 0)) throw new ArgumentOutOfRangeException(nameof(focusDistance), focusDistance, "The focus distance must be positive.");
        _pinhole = new PinholeCamera(worldFromCamera, fovYDegrees, width, height);
        _frame = new CameraFrame(worldFromCamera);
        _lensRadius = aperture / 2;
        _focusDistance = focusDistance;
    }

    public bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray)
    {
        Double3 focus = _frame.Origin + _pinhole.Direction(filmX, filmY) * _focusDistance;
        (double lx, double ly) = ConcentricDisk(lensU, lensV);
        Double3 lens = _frame.Origin + _frame.ToWorld(lx * _lensRadius, ly * _lensRadius, 0);
        ray = new RayState3(lens, focus - lens);
        return true;
    }

    /// <summary>
    /// Shirley–Chiu concentric map of the unit square onto the unit disk: area-preserving and continuous, so
    /// low-discrepancy lens samples stay well spread on the aperture.
    /// </summary>
    public static (double X, double Y) ConcentricDisk(double u, double v)
    {
        double a = 2 * u - 1, b = 2 * v - 1;
        if (a == 0 && b == 0) return (0, 0);
        double r, phi;
        if (Math.Abs(a) > Math.Abs(b)) { r = a; phi = Math.PI / 4 * (b / a); }
        else { r = b; phi = Math.PI / 2 - Math.PI / 4 * (a / b); }
        return (r * Math.Cos(phi), r * Math.Sin(phi));
    }
}
