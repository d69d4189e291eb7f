using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>What an escaping ray sees, looked up along its final direction.</summary>
public enum BackgroundKind : byte { Solid = 0, Gradient = 1, Celestial = 2, Equirect = 3, Stars = 4 }

/// <summary>Background description. Fields not used by <see cref="Kind"/> are ignored.</summary>
public sealed record BackgroundDesc
{
    public BackgroundKind Kind { get; init; } = BackgroundKind.Celestial;
    /// <summary>Solid colour; also the gradient's horizon colour.</summary>
    public Double3 Color { get; init; } = new(0.02, 0.02, 0.03);
    /// <summary>Gradient: colour towards the sky's +Y (zenith).</summary>
    public Double3 Top { get; init; } = new(0.3, 0.5, 0.9);
    /// <summary>Gradient: colour towards the sky's −Y (nadir).</summary>
    public Double3 Bottom { get; init; } = new(0.05, 0.05, 0.05);
    /// <summary>Celestial: spacing of the latitude/longitude grid in degrees (0 = no grid).</summary>
    public double GridSpacingDegrees { get; init; } = 15;
    public Double3 GridColor { get; init; } = new(0.15, 0.35, 0.6);
    /// <summary>Celestial: expected number of stars per steradian.</summary>
    public double StarDensity { get; init; } = 400;
    public double StarBrightness { get; init; } = 4;
    /// <summary>Equirect: decoded linear RGB pixels, row-major, 3 floats per pixel, top row = the sky's +Y.</summary>
    public float[]? ImagePixels { get; init; }
    public int ImageWidth { get; init; }
    public int ImageHeight { get; init; }
    /// <summary>Stars: the catalogue of point stars (directions in the sky's own frame) over the solid <see cref="Color"/>.</summary>
    public StarDesc[]? Stars { get; init; }
    /// <summary>
    /// Orientation of the sky in the world, for every kind: the sky's own direction s is seen along world direction
    /// WorldFromSky·s (so a gradient's zenith lies along WorldFromSky·(0, 1, 0)). Must be a proper rotation without
    /// translation; <see cref="Affine3.Identity"/> (the default) leaves the sky's +Y up and its −Z at the image centre.
    /// </summary>
    public Affine3 WorldFromSky { get; init; } = Affine3.Identity;
    /// <summary>Multiplier on the background radiance.</summary>
    public double Intensity { get; init; } = 1;
}
