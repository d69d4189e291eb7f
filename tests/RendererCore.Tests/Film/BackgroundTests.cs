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
        var px = new float[w * h * 3];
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
}
