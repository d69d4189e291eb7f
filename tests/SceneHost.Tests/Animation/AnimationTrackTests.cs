using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Animation;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Animation;

/// <summary>Each interpolation against its closed form (docs/SCENE_FORMAT.md, "Animation").</summary>
public class AnimationTrackTests
{
    private static AnimationTrack Track(Interpolation i, params (int Frame, double[] Value)[] keys) =>
        new("camera.position", i, Array.ConvertAll(keys, k => new Keyframe(k.Frame, k.Value)), Double3.Zero);

    [Theory]
    [InlineData(0, 1.0, -2.0)]
    [InlineData(3, 1.0 + 4.0 * 3 / 8, -2.0 + 10.0 * 3 / 8)]
    [InlineData(8, 5.0, 8.0)]
    public void LinearIsExactOnDyadicKeys(int frame, double x, double y)
    {
        // Keys 8 frames apart: u = f/8 and every product below is exact in binary, so equality is exact.
        var t = Track(Interpolation.Linear, (0, [1, -2]), (8, [5, 8]));
        Assert.Equal(new[] { x, y }, t.ValueAt(frame));
    }

    [Fact]
    public void LinearMatchesTheClosedFormEverywhere()
    {
        var t = Track(Interpolation.Linear, (10, [0.3]), (17, [2.9]), (40, [-1.1]));
        for (int f = 10; f <= 40; f++)
        {
            double expected = f <= 17 ? 0.3 + (2.9 - 0.3) * (f - 10) / 7.0 : 2.9 + (-1.1 - 2.9) * (f - 17) / 23.0;
            // a + (b − a)·u takes three roundings of values below 4: within 4 ulp(4) ≈ 3.6e-15.
            Assert.InRange(t.ValueAt(f)[0], expected - 4e-15, expected + 4e-15);
        }
    }

    [Fact]
    public void SmoothIsTheCubicEaseAndStopsAtEveryKey()
    {
        var t = Track(Interpolation.Smooth, (0, [2]), (16, [10]));
        for (int f = 0; f <= 16; f++)
        {
            double u = f / 16.0, expected = 2 + 8 * (3 * u * u - 2 * u * u * u);
            Assert.InRange(t.ValueAt(f)[0], expected - 1e-14, expected + 1e-14);
        }
        // Zero velocity at the keys: the first step moves by s(1/16)·8 = (3/256 − 2/4096)·8 ≈ 0.09, against 0.5 a frame for linear.
        Assert.Equal(8 * (3.0 / 256 - 2.0 / 4096), t.ValueAt(1)[0] - 2, 14);
        Assert.Equal(6.0, t.ValueAt(8)[0]); // the midpoint of the ease is the midpoint of the values
    }

    [Fact]
    public void StepHoldsEachKeyAndEndsHoldOutside()
    {
        var t = Track(Interpolation.Step, (5, [1]), (9, [4]));
        Assert.Equal([1.0], t.ValueAt(0));
        Assert.Equal([1.0], t.ValueAt(8));
        Assert.Equal([4.0], t.ValueAt(9));
        Assert.Equal([4.0], t.ValueAt(1000));
        var linear = Track(Interpolation.Linear, (5, [1]), (9, [4]));
        Assert.Equal([1.0], linear.ValueAt(2));
        Assert.Equal([4.0], linear.ValueAt(12));
    }

    [Fact]
    public void OrbitKeepsRadiusAndInclinationAndTurnsTheAzimuthLinearly()
    {
        const double r = 100, theta = 80 * Math.PI / 180;
        double[] At(double phi) => [r * Math.Sin(theta) * Math.Cos(phi), r * Math.Sin(theta) * Math.Sin(phi), r * Math.Cos(theta)];
        var t = Track(Interpolation.Orbit, (0, At(0)), (24, At(Math.PI / 2)), (48, At(Math.PI)));
        for (int f = 0; f <= 48; f++)
        {
            double[] got = t.ValueAt(f), want = At(f / 24.0 * Math.PI / 2);
            // The keys go through acos/atan2 and back through sin/cos: a few ulp of r = 100 (1.4e-14 each); 1e-12 is ample.
            for (int k = 0; k < 3; k++) Assert.InRange(got[k] - want[k], -1e-12, 1e-12);
        }
    }

    [Fact]
    public void OrbitTurnsTheShorterWayAcrossTheSeam()
    {
        double[] At(double deg) => [10 * Math.Cos(deg * Math.PI / 180), 10 * Math.Sin(deg * Math.PI / 180), 0];
        var t = new AnimationTrack("camera.position", Interpolation.Orbit, [new(0, At(350)), new(2, At(10))], Double3.Zero);
        double[] mid = t.ValueAt(1);
        Assert.InRange(mid[0] - 10, -1e-13, 1e-13);  // azimuth 0, not 180
        Assert.InRange(mid[1], -1e-13, 1e-13);
        var c = new Double3(1, 2, 3);
        Assert.NotNull(OrbitPath.Problem(c + new Double3(5, 0, 0), c - new Double3(5, 0, 0), c));   // half a turn apart
        Assert.NotNull(OrbitPath.Problem(c + new Double3(0, 0, 5), c + new Double3(5, 0, 0), c));   // on the pole
        Assert.Null(OrbitPath.Problem(c + new Double3(5, 0, 0), c + new Double3(0, 5, 1), c));
    }
}
