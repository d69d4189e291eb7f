using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

public class EquirectangularCameraTests
{
    /// <summary>
    /// Closed form: longitude φ = atan2(d·right, d·forward) and latitude λ = asin(d·up) of every ray are linear in the
    /// film point, φ = 2π(x/W − ½), λ = π(½ − y/H). Tolerance 1e-12 rad (double atan2/asin rounding, ≈1e-16).
    /// </summary>
    [Fact]
    public void LongitudeAndLatitudeAreLinearInTheFilmPoint()
    {
        const int W = 360, H = 180;
        Affine3 m = CameraTestFrames.Turned;
        var camera = new EquirectangularCamera(m, W, H);
        for (double y = 0.5; y < H; y += 7.9)
            for (double x = 0.5; x < W; x += 11.3)
            {
                Assert.True(camera.TryGenerateRay(x, y, 0.5, 0.5, out var ray));
                Assert.Equal(m.T, ray.Position);
                Assert.Equal(1, ray.Direction.Length(), 12);
                Double3 local = CameraTestFrames.Local(m, ray.Direction);
                Assert.Equal(Math.PI * (0.5 - y / H), Math.Asin(local.Y), 12);
                Assert.Equal(2 * Math.PI * (x / W - 0.5), Math.Atan2(local.X, local.Z), 12);
            }
    }

    /// <summary>
    /// The film covers the whole sphere once: Σ over pixels of the pixel's solid angle cos λ Δφ Δλ (midpoint rule, each
    /// pixel's λ from its centre ray) equals 4π. Midpoint rule error on ∫cos λ over [−π/2, π/2] with 90 rows: (π/90)²/24 × 2
    /// ≈ 1e-4 relative; bound 2e-4.
    /// </summary>
    [Fact]
    public void PixelSolidAnglesSumToTheWholeSphere()
    {
        const int W = 180, H = 90;
        var camera = new EquirectangularCamera(Affine3.Identity, W, H);
        double total = 0, cell = 2 * Math.PI / W * (Math.PI / H);
        for (int py = 0; py < H; py++)
            for (int px = 0; px < W; px++)
            {
                camera.TryGenerateRay(px + 0.5, py + 0.5, 0.5, 0.5, out var ray);
                total += Math.Sqrt(1 - ray.Direction.Y * ray.Direction.Y) * cell; // cos λ, with up = +Y
            }
        Assert.True(Math.Abs(total / (4 * Math.PI) - 1) < 2e-4, $"Σ solid angle = {total}, 4π = {4 * Math.PI}");
    }
}
