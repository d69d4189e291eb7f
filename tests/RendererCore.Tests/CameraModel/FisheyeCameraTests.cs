using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

public class FisheyeCameraTests
{
    /// <summary>
    /// Closed forms, for film points all over a 300×200 film: the angle off axis θ = arccos(d·forward) must satisfy the
    /// mapping's radius law (equidistant r = f θ, equisolid r = 2 f sin(θ/2), with f fixed by the film height spanning
    /// fovY) and the azimuth in the camera's right–up plane must equal the film point's. Tolerance 1e-12 rad: one
    /// arccos/atan2 of doubles (≈1e-16 relative) amplified near θ = 0 by arccos's slope is well below it.
    /// </summary>
    [Theory]
    [InlineData(false, 180.0)]
    [InlineData(false, 300.0)]
    [InlineData(true, 180.0)]
    [InlineData(true, 360.0)]
    public void DirectionFollowsTheRadiusLaw(bool equisolid, double fovY)
    {
        const int W = 300, H = 200;
        Affine3 m = CameraTestFrames.Turned;
        var camera = new FisheyeCamera(m, fovY, W, H, equisolid);
        double half = fovY * Math.PI / 360;
        double f = H / 2.0 / (equisolid ? 2 * Math.Sin(half / 2) : half);
        int checkedPoints = 0;
        for (double y = 0.25; y < H; y += 13.7)
            for (double x = 0.5; x < W; x += 17.3)
            {
                double dx = x - W / 2.0, dy = H / 2.0 - y, r = Math.Sqrt(dx * dx + dy * dy);
                bool sees = equisolid ? r <= 2 * f : r / f <= Math.PI;
                Assert.Equal(sees, camera.TryGenerateRay(x, y, 0.5, 0.5, out var ray));
                if (!sees) continue;
                checkedPoints++;
                Assert.Equal(m.T, ray.Position);
                Double3 local = CameraTestFrames.Local(m, ray.Direction);
                double theta = Math.Acos(Math.Clamp(local.Z, -1, 1));
                double expectedR = equisolid ? 2 * f * Math.Sin(theta / 2) : f * theta;
                Assert.True(Math.Abs(expectedR - r) < 1e-9 * Math.Max(1, r), $"r = {r}, law gives {expectedR} at θ = {theta}");
                if (r > 1e-6 && theta < Math.PI - 1e-6)
                    Assert.True(Math.Abs(Math.IEEERemainder(Math.Atan2(local.Y, local.X) - Math.Atan2(dy, dx), 2 * Math.PI)) < 1e-12);
            }
        Assert.True(checkedPoints > 100);
    }

    [Fact]
    public void TopEdgeIsHalfTheFieldOfViewAboveTheAxis()
    {
        var camera = new FisheyeCamera(Affine3.Identity, 120, 64, 64, equisolid: false);
        Assert.True(camera.TryGenerateRay(32, 0, 0.5, 0.5, out var top));
        // Identity camera: forward −Z, up +Y; the top edge is 60° up.
        Assert.Equal(Math.PI / 3, Math.Atan2(top.Direction.Y, -top.Direction.Z), 12);
    }

    [Fact]
    public void FieldOfViewOutsideItsRangeIsRefused()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new FisheyeCamera(Affine3.Identity, 361, 10, 10, false));
        Assert.Throws<ArgumentOutOfRangeException>(() => new FisheyeCamera(Affine3.Identity, 0, 10, 10, true));
    }
}
