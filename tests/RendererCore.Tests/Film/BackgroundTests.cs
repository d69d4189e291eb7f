using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

public class BackgroundTests
{
    [Fact]
    public void EquirectMapsForwardToTheCentreAndUpToTheTopRow()
    {
        // 4×2 image, each pixel its own colour (R = column, G = row) so the lookup can be read back.
        int w = 4, h = 2;
        float[] px = new float[w * h * 3];
        for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) { px[(y * w + x) * 3] = x; px[(y * w + x) * 3 + 1] = y; }
        var bg = new Background(new BackgroundDesc { Kind = BackgroundKind.Equirect, ImagePixels = px, ImageWidth = w, ImageHeight = h });
        // −Z has longitude 0: the seam between columns 1 and 2 (bilinear ⇒ R = 1.5); the horizon is between rows (G = 0.5).
        Double3 forward = bg.Radiance(new Double3(0, 0, -1));
        Assert.Equal(1.5, forward.X, 12);
        Assert.Equal(0.5, forward.Y, 12);
        // Straight up is the top row (G = 0), straight down the bottom row (G = 1).
        Assert.Equal(0, bg.Radiance(new Double3(0, 1, 0)).Y, 12);
        Assert.Equal(1, bg.Radiance(new Double3(0, -1, 0)).Y, 12);
    }

    [Fact]
    public void GradientBlendsHorizonToZenithAndNadir()
    {
        var bg = new Background(new BackgroundDesc { Kind = BackgroundKind.Gradient, Color = new Double3(1, 1, 1), Top = new Double3(0, 0, 1), Bottom = default });
        Assert.Equal(new Double3(1, 1, 1), bg.Radiance(new Double3(1, 0, 0)));
        Assert.Equal(new Double3(0, 0, 1), bg.Radiance(new Double3(0, 1, 0)));
        Assert.Equal(default, bg.Radiance(new Double3(0, -1, 0)));
    }

    [Fact]
    public void CelestialSkyIsDeterministicAndHasStarsAndGridLines()
    {
        var desc = new BackgroundDesc { Kind = BackgroundKind.Celestial, Color = default, GridSpacingDegrees = 15, StarDensity = 2000 };
        var a = new Background(desc);
        var b = new Background(desc);
        int bright = 0;
        ulong state = 3;
        for (int i = 0; i < 20000; i++)
        {
            var d = new Double3(Hashing.NextUnit(ref state) - 0.5, Hashing.NextUnit(ref state) - 0.5, Hashing.NextUnit(ref state) - 0.5);
            Assert.Equal(a.Radiance(d), b.Radiance(d));
            if (a.Radiance(d).X > 0.05) bright++;
        }
        Assert.True(bright > 0);
        // The equator is a grid line: it takes the grid colour there.
        Assert.Equal(desc.GridColor.Y, a.Radiance(new Double3(0.3, 0, -1)).Y, 1);
    }

    // Rotated skies. Expected directions are worked out by hand from right-handed rotations (cos 90° = 6e-17 is the only
    // rounding); 1e-12 covers that and the normalise / asin / atan2 of the lookup on unit vectors.
    private const double Tol = 1e-12;

    private static Affine3 Euler(double x, double y, double z) => Affine3.FromTrs(Double3.Zero, new Double3(x, y, z), Double3.One);

    [Fact]
    public void GradientZenithFollowsTheRotation()
    {
        // 30° about +X turns the sky's +Y to (0, cos 30°, sin 30°).
        var bg = new Background(new BackgroundDesc
        {
            Kind = BackgroundKind.Gradient, Color = new Double3(1, 1, 1), Top = new Double3(0, 0, 1), Bottom = default, WorldFromSky = Euler(30, 0, 0),
        });
        AssertNear(new Double3(0, 0, 1), bg.Radiance(new Double3(0, Math.Cos(Math.PI / 6), Math.Sin(Math.PI / 6))));
        AssertNear(default, bg.Radiance(new Double3(0, -Math.Cos(Math.PI / 6), -Math.Sin(Math.PI / 6))));
        // World +Y is now 30° from the zenith: the blend weight is the sky-frame height cos 30°.
        double t = Math.Cos(Math.PI / 6);
        AssertNear(new Double3(1 - t, 1 - t, 1), bg.Radiance(new Double3(0, 1, 0)));
    }

    [Fact]
    public void EquirectTexelMovesWithTheRotationAboutY()
    {
        // 4×2 image, R = column; −Z of the sky (longitude 0) reads R = 1.5. A right-handed 90° turn about +Y takes −Z to −X,
        // so the old scalar "rotation": 90 (a lookup at longitude + 90°) and the vector [0, 90, 0] both show it there.
        int w = 4, h = 2;
        float[] px = new float[w * h * 3];
        for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++) px[(y * w + x) * 3] = x;
        var bg = new Background(new BackgroundDesc { Kind = BackgroundKind.Equirect, ImagePixels = px, ImageWidth = w, ImageHeight = h, WorldFromSky = Euler(0, 90, 0) });
        Assert.Equal(1.5, bg.Radiance(new Double3(-1, 0, 0)).X, 12);
        // Sky +X (longitude 90°, between columns 2 and 3) is now at world −Z; the texel the unrotated sky showed there has moved away.
        Assert.Equal(2.5, bg.Radiance(new Double3(0, 0, -1)).X, 12);
    }

    [Fact]
    public void EulerAnglesComposeXThenYThenZLikeObjectRotations()
    {
        // [90, 90, 0] as an object rotation: X first takes the sky's +Y to +Z, then Y takes +Z to +X. (Y first would
        // leave +Y alone and X would then take it to +Z.) The gradient's zenith colour marks where the sky's +Y went.
        var bg = new Background(new BackgroundDesc
        {
            Kind = BackgroundKind.Gradient, Color = default, Top = new Double3(1, 0, 0), Bottom = new Double3(0, 1, 0), WorldFromSky = Euler(90, 90, 0),
        });
        AssertNear(new Double3(1, 0, 0), bg.Radiance(new Double3(1, 0, 0)));
        AssertNear(new Double3(0, 1, 0), bg.Radiance(new Double3(-1, 0, 0)));
        AssertNear(default, bg.Radiance(new Double3(0, 0, 1)));
    }

    [Fact]
    public void CelestialGridTurnsItsPoleOntoZ()
    {
        // [90, 0, 0] puts the grid's pole (sky +Y) on world +z: a world direction d is the sky direction (d.x, d.z, −d.y),
        // so sky latitude = asin(d.z) and sky longitude = atan2(d.x, d.y).
        var desc = new BackgroundDesc { Kind = BackgroundKind.Celestial, Color = default, GridSpacingDegrees = 15, StarDensity = 0 };
        var upright = new Background(desc);
        var turned = new Background(desc with { WorldFromSky = Euler(90, 0, 0) });
        double c30 = Math.Cos(Math.PI / 6), rad = Math.PI / 180;
        // 30° above the plane z = 0 at azimuth 20° from +x: the turned sky's latitude line 30° (longitude 70°, off its
        // meridians); for the upright sky it is latitude 17.2°, longitude 121.6°, 1.5° or more from every line.
        var onTurnedLine = new Double3(c30 * Math.Cos(20 * rad), c30 * Math.Sin(20 * rad), 0.5);
        AssertNear(desc.GridColor, turned.Radiance(onTurnedLine));
        AssertNear(default, upright.Radiance(onTurnedLine));
        // The upright sky's latitude 30° at longitude 50°; the turned sky has it at latitude −33.8°, longitude 53.0°.
        var onUprightLine = new Double3(c30 * Math.Sin(50 * rad), 0.5, -c30 * Math.Cos(50 * rad));
        AssertNear(desc.GridColor, upright.Radiance(onUprightLine));
        AssertNear(default, turned.Radiance(onUprightLine));
    }

    [Fact]
    public void NonRotationsAreRejected()
    {
        var scaled = Affine3.FromTrs(Double3.Zero, new Double3(10, 0, 0), new Double3(1, 1, 1.001));
        var mirrored = Affine3.FromTrs(Double3.Zero, Double3.Zero, new Double3(-1, 1, 1));
        var moved = Affine3.Translation(new Double3(0, 1, 0));
        foreach (Affine3 m in new[] { scaled, mirrored, moved })
        {
            var e = Assert.Throws<ArgumentException>(() => new Background(new BackgroundDesc { WorldFromSky = m }));
            Assert.Contains("WorldFromSky", e.Message);
        }
    }

    private static void AssertNear(Double3 expected, Double3 actual) =>
        Assert.True((expected - actual).Length() <= Tol, $"expected {expected}, got {actual}");
}
