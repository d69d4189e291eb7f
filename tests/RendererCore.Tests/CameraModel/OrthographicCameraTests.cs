using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

public class OrthographicCameraTests
{
    /// <summary>
    /// Closed form: every ray points along forward, and its start lies in the camera plane at
    /// ((2x/W − 1) h·W/(2H), (1 − 2y/H) h/2) along (right, up) for a window of height h. Tolerance 1e-12 (a few roundings
    /// of O(1) numbers).
    /// </summary>
    [Fact]
    public void RaysAreParallelAndStartOnTheWindow()
    {
        const int W = 120, H = 80;
        const double ViewHeight = 3;
        Affine3 m = CameraTestFrames.Turned;
        var camera = new OrthographicCamera(m, ViewHeight, W, H);
        Double3 right = m.TransformVector(Double3.UnitX).Normalized(), up = m.TransformVector(Double3.UnitY).Normalized();
        for (double y = 0; y <= H; y += 9.5)
            for (double x = 0; x <= W; x += 12.5)
            {
                Assert.True(camera.TryGenerateRay(x, y, 0.5, 0.5, out var ray));
                Double3 local = CameraTestFrames.Local(m, ray.Direction);
                Assert.Equal(1, local.Z, 12);
                Double3 offset = ray.Position - m.T;
                Assert.Equal((2 * x / W - 1) * ViewHeight * W / (2.0 * H), Double3.Dot(offset, right), 12);
                Assert.Equal((1 - 2 * y / H) * ViewHeight / 2, Double3.Dot(offset, up), 12);
                Assert.Equal(0, Double3.Dot(offset, m.TransformVector(Double3.UnitZ).Normalized()), 12);
            }
    }
}
