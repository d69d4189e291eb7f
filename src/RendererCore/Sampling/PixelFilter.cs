using System;
using XPrimeRay.RendererCore.Sampling;

namespace XPrimeRay.RendererCore.Sampling;

/// <summary>
/// A separable reconstruction filter f(x, y) = f₁(x) f₁(y), with support [−radius, radius]² in pixels about the
/// pixel's centre. The film integrates each pixel against it by filter importance sampling: a sample's offset is drawn
/// with density ∝ |f| and carries the sign of f as its weight (<see cref="FilterSampler"/>), so a sample contributes to
/// its own pixel only and rows stay independent (determinism at any thread count).
/// </summary>
public sealed record PixelFilter(FilterKind Kind, double Radius)
{
    /// <summary>The box over the pixel: uniform sub-pixel offsets, the plain mean.</summary>
    public static PixelFilter Box { get; } = new(FilterKind.Box, 0.5);

    /// <summary>The default radius of each kind in pixels: ½ box, 1.5 Gaussian (σ = ½), 2 Mitchell (its natural support).</summary>
    public static double DefaultRadius(FilterKind kind) => kind switch { FilterKind.Box => 0.5, FilterKind.Gaussian => 1.5, _ => 2 };

    /// <summary>f₁(x): the one-dimensional filter (unnormalised).</summary>
    public double Evaluate(double x)
    {
        double a = Math.Abs(x);
        if (a > Radius) return 0;
        switch (Kind)
        {
            case FilterKind.Box: return 1;
            case FilterKind.Gaussian:
                double sigma = Radius / 3;
                return Math.Exp(-a * a / (2 * sigma * sigma)) - Math.Exp(-Radius * Radius / (2 * sigma * sigma));
            default:
                return Mitchell(2 * a / Radius);
        }
    }

    /// <summary>Mitchell–Netravali (1988) cubic on t ∈ [0, 2] with B = C = ⅓.</summary>
    private static double Mitchell(double t)
    {
        const double B = 1.0 / 3, C = 1.0 / 3;
        if (t < 1) return ((12 - 9 * B - 6 * C) * t * t * t + (-18 + 12 * B + 6 * C) * t * t + (6 - 2 * B)) / 6;
        if (t < 2) return ((-B - 6 * C) * t * t * t + (6 * B + 30 * C) * t * t + (-12 * B - 48 * C) * t + (8 * B + 24 * C)) / 6;
        return 0;
    }
}
