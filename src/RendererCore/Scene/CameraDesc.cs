using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>Pinhole camera. Forward is −Z of <see cref="WorldFromCamera"/> (Godot convention), up is +Y.</summary>
public sealed record CameraDesc
{
    public Affine3 WorldFromCamera { get; init; } = Affine3.Identity;
    /// <summary>Vertical field of view in degrees, in (0, 180).</summary>
    public double FovYDegrees { get; init; } = 60;
    public int Width { get; init; } = 640;
    public int Height { get; init; } = 360;
    public int SamplesPerPixel { get; init; } = 1;
}
