using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.CameraModel;

public class PinholeCameraTests
{
    [Fact]
    public void CentreLooksForwardAndEdgesSpanTheFieldOfView()
    {
        var camera = new PinholeCamera(Affine3.Translation(new Double3(1, 2, 3)), 60, 200, 100);
        var centre = camera.GenerateRay(99, 49, 1, 1); // film point (100, 50): the exact centre
        Assert.Equal(new Double3(1, 2, 3), centre.Position);
        Assert.True((centre.Direction - new Double3(0, 0, -1)).Length() < 1e-15);
        // Top edge of the film (y = 0) is fovY/2 above the axis: 30°, to rounding (1e-12 rad).
        var top = camera.GenerateRay(99, 0, 1, 0);
        Assert.Equal(Math.PI / 6, Math.Atan2(top.Direction.Y, -top.Direction.Z), 12);
        // Right edge: horizontal half-angle atan(aspect·tan 30°).
        var right = camera.GenerateRay(199, 49, 1, 1);
        Assert.Equal(Math.Atan(2 * Math.Tan(Math.PI / 6)), Math.Atan2(right.Direction.X, -right.Direction.Z), 12);
    }

    [Fact]
    public void RotatedCameraFollowsItsFrame()
    {
        // +90° about Y turns the camera's −Z into world −X.
        var camera = new PinholeCamera(Affine3.FromTrs(default, new Double3(0, 90, 0), Double3.One), 45, 10, 10);
        var ray = camera.GenerateRay(4, 4, 1, 1);
        Assert.True((ray.Direction - new Double3(-1, 0, 0)).Length() < 1e-12);
    }
}
