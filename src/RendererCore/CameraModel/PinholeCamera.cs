using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>Flat-space pinhole: forward −Z, up +Y, right +X of the camera transform (Godot convention).</summary>
public readonly struct PinholeCamera : ICameraModelProvider
{
    private readonly CameraFrame _frame;
    private readonly double _tanHalfY, _aspect;

    public int Width { get; }
    public int Height { get; }

    public PinholeCamera(CameraDesc camera) : this(camera.WorldFromCamera, camera.FovYDegrees, camera.Width, camera.Height) { }

    public PinholeCamera(Affine3 worldFromCamera, double fovYDegrees, int width, int height)
    {
        if (width <= 0 || height <= 0) throw new ArgumentOutOfRangeException(nameof(width), "Film size must be positive.");
        _frame = new CameraFrame(worldFromCamera);
        _tanHalfY = Math.Tan(fovYDegrees * Math.PI / 360);
        _aspect = (double)width / height;
        Width = width; Height = height;
    }

    /// <summary>The ray through film point (px + u, py + v), with (u, v) ∈ [0, 1)² the sub-pixel offset; pixel (0, 0) is top-left.</summary>
    public RayState3 GenerateRay(int px, int py, double u, double v) => new(_frame.Origin, Direction(px + u, py + v));

    public bool TryGenerateRay(double filmX, double filmY, double lensU, double lensV, out RayState3 ray)
    {
        ray = new RayState3(_frame.Origin, Direction(filmX, filmY));
        return true;
    }

    /// <summary>The (unnormalised) direction through a film point: forward component 1.</summary>
    internal Double3 Direction(double filmX, double filmY)
    {
        double sx = (2 * filmX / Width - 1) * _tanHalfY * _aspect;
        double sy = (1 - 2 * filmY / Height) * _tanHalfY;
        return _frame.ToWorld(sx, sy, 1);
    }
}
