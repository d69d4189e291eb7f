using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// A fisheye centred on the film: a film point at radius r (pixels) from the centre, at angle α from the right axis,
/// looks θ off the forward axis towards (right cos α + up sin α). Equidistant: r = f θ; equisolid: r = 2 f sin(θ/2).
/// f is chosen so the film's height spans <c>fovY</c> (θ = fovY/2 at the top and bottom edges); film points whose
/// θ would pass π (behind the camera) see nothing.
/// </summary>
public readonly struct FisheyeCamera : ICameraModelProvider
{
    private readonly CameraFrame _frame;
    private readonly bool _equisolid;
    private readonly double _focalPixels;

    public int Width { get; }
    public int Height { get; }

    /// <exception cref="ArgumentOutOfRangeException">Film size not positive, or fovY outside (0, 360].</exception>
    public FisheyeCamera(Affine3 worldFromCamera, double fovYDegrees, int width, int height, bool equisolid)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), "Film size must be positive.");
        if (!(fovYDegrees > 0 && fovYDegrees <= 360)) throw new ArgumentOutOfRangeException(nameof(fovYDegrees), fovYDegrees, "A fisheye's fovY must lie in (0, 360].");
        _frame = new CameraFrame(worldFromCamera);
        _equisolid = equisolid;
        double halfTheta = fovYDegrees * Math.PI / 360;
        _focalPixels = height / 2.0 / (equisolid ? 2 * Math.Sin(halfTheta / 2) : halfTheta);
        Width = width; Height = height;
    }

    public bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray)
    {
        double dx = filmX - Width / 2.0, dy = Height / 2.0 - filmY;
        double r = Math.Sqrt(dx * dx + dy * dy);
        double theta;
        if (_equisolid)
        {
            double s = r / (2 * _focalPixels);
            if (s > 1) { ray = default; return false; }
            theta = 2 * Math.Asin(s);
        }
        else theta = r / _focalPixels;
        if (theta > Math.PI) { ray = default; return false; }
        double sinT = Math.Sin(theta);
        double cx = r > 0 ? dx / r : 0, cy = r > 0 ? dy / r : 0;
        ray = new RayState3(_frame.Origin, _frame.ToWorld(sinT * cx, sinT * cy, Math.Cos(theta)));
        return true;
    }
}
