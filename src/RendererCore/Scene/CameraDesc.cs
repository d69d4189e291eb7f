using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Sampling;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// The scene camera: where it is, its model, its film and how the film is sampled. Forward is −Z of
/// <see cref="WorldFromCamera"/> (Godot convention), up is +Y.
/// </summary>
public sealed record CameraDesc
{
    public Affine3 WorldFromCamera { get; init; } = Affine3.Identity;
    /// <summary>The film → ray map (<see cref="FilmCamera"/> builds it).</summary>
    public CameraModelKind Model { get; init; } = CameraModelKind.Pinhole;
    /// <summary>
    /// Vertical field of view in degrees: in (0, 180) for pinhole and thin lens, (0, 360] for the fisheyes (the angle
    /// the film's height spans); not used by the equirectangular and orthographic models.
    /// </summary>
    public double FovYDegrees { get; init; } = 60;
    /// <summary>Thin-lens aperture diameter in world units (null: <see cref="FilmCamera.Aperture"/>'s default).</summary>
    public double? Aperture { get; init; }
    /// <summary>Thin-lens focus distance along forward in world units (null: <see cref="TargetDistance"/>).</summary>
    public double? FocusDistance { get; init; }
    /// <summary>Orthographic window height in world units (null: derived from fovY at <see cref="TargetDistance"/>).</summary>
    public double? ViewHeight { get; init; }
    /// <summary>Distance from the camera to the point it was aimed at with lookAt (null when aimed otherwise).</summary>
    public double? TargetDistance { get; init; }
    public int Width { get; init; } = 640;
    public int Height { get; init; } = 360;
    /// <summary>Samples per pixel: every pixel's count, or the cap when <see cref="Adaptive"/> is on.</summary>
    public int SamplesPerPixel { get; init; } = 1;
    /// <summary>How sub-pixel samples are placed and weighted.</summary>
    public PixelFilter Filter { get; init; } = PixelFilter.Box;
    /// <summary>Per-pixel stopping rule (default off: every pixel takes <see cref="SamplesPerPixel"/>).</summary>
    public AdaptiveSampling Adaptive { get; init; } = AdaptiveSampling.Off;
}
