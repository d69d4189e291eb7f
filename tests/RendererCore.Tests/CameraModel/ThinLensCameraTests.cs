using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

public class ThinLensCameraTests
{
    private const int W = 160, H = 90;
    private const double Fov = 50, Aperture = 0.4, Focus = 5;

    /// <summary>Where a ray crosses the plane at <paramref name="depth"/> along the camera's forward axis.</summary>
    private static Double3 AtDepth(in XPrimeRay.RendererCore.Transport.RayState3 ray, Affine3 m, double depth)
    {
        Double3 forward = -m.TransformVector(Double3.UnitZ).Normalized();
        double t = (depth - Double3.Dot(ray.Position - m.T, forward)) / Double3.Dot(ray.Direction, forward);
        return ray.Position + ray.Direction * t;
    }

    /// <summary>
    /// Thin-lens optics: every ray of a film point, whatever its lens point, passes through the pinhole ray's point on the
    /// focal plane (sharp focus), and starts on the aperture disk. Tolerance 1e-12 world units (roundings of O(10) numbers).
    /// </summary>
    [Fact]
    public void RaysOfAFilmPointMeetOnTheFocalPlane()
    {
        Affine3 m = CameraTestFrames.Turned;
        var lens = new ThinLensCamera(m, Fov, W, H, Aperture, Focus);
        var pinhole = new PinholeCamera(m, Fov, W, H);
        foreach ((double x, double y) in new[] { (80.0, 45.0), (3.2, 7.7), (150.1, 88.0) })
        {
            Double3 sharp = AtDepth(pinhole.GenerateRay(0, 0, x, y), m, Focus);
            for (double lu = 0; lu < 1; lu += 0.13)
                for (double lv = 0; lv < 1; lv += 0.17)
                {
                    lens.TryGenerateRay(x, y, lu, lv, out var ray);
                    Assert.True((AtDepth(ray, m, Focus) - sharp).Length() < 1e-12);
                    Assert.True((ray.Position - m.T).Length() <= Aperture / 2 + 1e-12);
                }
        }
    }

    /// <summary>
    /// The circle of confusion: the rays of one film point cross the plane at depth z on a disk of diameter
    /// A·|z − F|/F (similar triangles between the aperture and the focal point) centred on the pinhole ray. Lens samples
    /// on a 41 × 41 grid including the square's edges reach the rim (the concentric map sends the edges to the circle),
    /// so the largest spread equals the radius to rounding (1e-12), and no ray falls outside it.
    /// </summary>
    [Theory]
    [InlineData(1.0)]
    [InlineData(2.5)]
    [InlineData(12.0)]
    public void CircleOfConfusionHasTheThinLensDiameter(double depth)
    {
        Affine3 m = CameraTestFrames.Turned;
        var lens = new ThinLensCamera(m, Fov, W, H, Aperture, Focus);
        Double3 centre = AtDepth(new PinholeCamera(m, Fov, W, H).GenerateRay(0, 0, 40.5, 60.25), m, depth);
        double widest = 0;
        for (int i = 0; i <= 40; i++)
            for (int j = 0; j <= 40; j++)
            {
                lens.TryGenerateRay(40.5, 60.25, i / 40.0, j / 40.0, out var ray);
                widest = Math.Max(widest, (AtDepth(ray, m, depth) - centre).Length());
            }
        double expected = Aperture * Math.Abs(depth - Focus) / Focus / 2;
        Assert.True(Math.Abs(widest - expected) < 1e-12, $"spread radius {widest}, thin-lens circle of confusion radius {expected}");
    }

    /// <summary>
    /// The concentric map keeps area: the share of a uniform 200 × 200 grid of lens samples inside radius ρ is ρ²
    /// (uniform on the disk). Grid quadrature error of a disk's area ~ perimeter × cell / area ≈ 2/(ρ·200): bound 0.012.
    /// </summary>
    [Fact]
    public void LensSamplesAreUniformOnTheAperture()
    {
        const int N = 200;
        foreach (double rho in new[] { 0.3, 0.6, 0.9 })
        {
            int inside = 0;
            for (int i = 0; i < N; i++)
                for (int j = 0; j < N; j++)
                {
                    (double x, double y) = ThinLensCamera.ConcentricDisk((i + 0.5) / N, (j + 0.5) / N);
                    if (x * x + y * y < rho * rho) inside++;
                }
            Assert.True(Math.Abs(inside / (double)(N * N) - rho * rho) < 0.012, $"ρ = {rho}: share {inside / (double)(N * N)}");
        }
    }

    [Fact]
    public void ZeroApertureIsThePinhole()
    {
        Affine3 m = CameraTestFrames.Turned;
        var lens = new ThinLensCamera(m, Fov, W, H, 0, Focus);
        var pinhole = new PinholeCamera(m, Fov, W, H);
        lens.TryGenerateRay(17.3, 41.9, 0.9, 0.1, out var a);
        var b = pinhole.GenerateRay(17, 41, 0.3, 0.9);
        Assert.Equal(b.Position, a.Position);
        Assert.True((a.Direction.Normalized() - b.Direction.Normalized()).Length() < 1e-14);
    }
}
