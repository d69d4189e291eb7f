using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// How a geodesic transport turns the film's scene rays (<see cref="Transport.RayState3"/> from
/// <see cref="CameraModel.PinholeCamera"/>) into photon momenta: the pixel's world direction is expressed in
/// the camera's axes (right, up, forward), and that local direction is launched through the
/// <see cref="ObserverTetrad"/> of the chosen observer at the ray's origin. So the film pipeline keeps
/// generating RayState3 while k^μ comes from the observer's frame. Disabled (default): coordinate-basis launch.
/// </summary>
public readonly struct TetradLaunch
{
    public bool Enabled => _enabled != 0;
    // A byte, not a bool: bool is not blittable, and GPU kernels take this struct by value.
    private readonly byte _enabled;
    public readonly ObserverKind Observer;
    /// <summary>Orbit radius for <see cref="ObserverKind.Circular"/> (≤ 0: the camera's own orbital radius).</summary>
    public readonly double OrbitRadius;
    /// <summary>The camera's origin and unit axes in the scene (as <see cref="CameraModel.PinholeCamera"/> takes them).</summary>
    public readonly Double3 Origin, Right, Up, Forward;

    public TetradLaunch(ObserverKind observer, double orbitRadius, Double3 origin, Double3 right, Double3 up, Double3 forward)
    {
        _enabled = 1; Observer = observer; OrbitRadius = orbitRadius;
        Origin = origin; Right = right.Normalized(); Up = up.Normalized(); Forward = forward.Normalized();
    }

    /// <summary>The launch of a scene camera, with PinholeCamera's axes (forward −Z, up +Y, right +X of the camera transform).</summary>
    public static TetradLaunch ForCamera(CameraDesc camera, ObserverKind observer, double orbitRadius)
    {
        Affine3 m = camera.WorldFromCamera;
        return new TetradLaunch(observer, orbitRadius, m.T, m.TransformVector(Double3.UnitX), m.TransformVector(Double3.UnitY),
            -m.TransformVector(Double3.UnitZ));
    }

    /// <summary>A world direction's components along (right, up, forward).</summary>
    public Double3 ToLocal(Double3 world) => new(Double3.Dot(world, Right), Double3.Dot(world, Up), Double3.Dot(world, Forward));

    /// <summary>A local (right, up, forward) direction in the world.</summary>
    public Double3 ToWorld(Double3 local) => Right * local.X + Up * local.Y + Forward * local.Z;
}
