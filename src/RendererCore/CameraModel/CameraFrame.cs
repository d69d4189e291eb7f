using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// A camera's origin and unit axes in the scene: right +X, up +Y, forward −Z of its transform (Godot convention).
/// Every camera model and <see cref="TetradLaunch"/> take their axes from here, so the film's local
/// directions mean the same thing in flat space and in an observer's frame.
/// </summary>
public readonly struct CameraFrame
{
    public readonly Double3 Origin, Right, Up, Forward;

    public CameraFrame(Affine3 worldFromCamera)
    {
        Origin = worldFromCamera.T;
        Right = worldFromCamera.TransformVector(Double3.UnitX).Normalized();
        Up = worldFromCamera.TransformVector(Double3.UnitY).Normalized();
        Forward = -worldFromCamera.TransformVector(Double3.UnitZ).Normalized();
    }

    /// <summary>A local (right, up, forward) vector in the world.</summary>
    public Double3 ToWorld(double right, double up, double forward) => Right * right + Up * up + Forward * forward;
}
