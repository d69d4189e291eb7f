using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>Flat-space pinhole: forward −Z, up +Y, right +X of the camera transform (Godot convention).</summary>
public readonly struct PinholeCamera : ICameraModelProvider
{
    private readonly Double3 _origin, _right, _up, _forward;
    private readonly double _tanHalfY, _aspect;

    public int Width { get; }
    public int Height { get; }

    public PinholeCamera(CameraDesc camera) : this(camera.WorldFromCamera, camera.FovYDegrees, camera.Width, camera.Height) { }

    public PinholeCamera(Affine3 worldFromCamera, double fovYDegrees, int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), "Film size must be positive.");
        _origin = worldFromCamera.T;
        _right = worldFromCamera.TransformVector(Double3.UnitX).Normalized();
        _up = worldFromCamera.TransformVector(Double3.UnitY).Normalized();
        _forward = -worldFromCamera.TransformVector(Double3.UnitZ).Normalized();
        _tanHalfY = Math.Tan(fovYDegrees * Math.PI / 360);
        _aspect = (double)width / height;
        Width = width; Height = height;
    }

    public RayState3 GenerateRay(int px, int py, double u, double v)
    {
        double sx = (2 * (px + u) / Width - 1) * _tanHalfY * _aspect;
        double sy = (1 - 2 * (py + v) / Height) * _tanHalfY;
        return new RayState3(_origin, _forward + _right * sx + _up * sy);
    }
}
