using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

public class TextureSamplingTests
{
    // Inputs are small integers (exact in float); the sample coordinates are not all exact in binary, so a
    // lookup rounds a few times at ≈ 1e-16 relative on values ≤ 50: 1e-12 leaves a wide margin yet would
    // catch any wrong texel or weight, which moves the result by ≥ 0.1.
    private const double Tol = 1e-12;

    /// <summary>Texture whose texel (x, y) is (f, 10·f, 7) with f = x + width·y: red tells the texel apart.</summary>
    private static TextureDesc Indexed(int width, int height)
    {
        float[] px = new float[3 * width * height];
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++)
            {
                int f = x + width * y, o = 3 * f;
                px[o] = f; px[o + 1] = 10 * f; px[o + 2] = 7;
            }
        return new TextureDesc(px, width, height);
    }

    private static void AssertRed(double expected, Double3 rgb)
    {
        Assert.InRange(rgb.X, expected - Tol, expected + Tol);
        Assert.InRange(rgb.Y, 10 * expected - 10 * Tol, 10 * expected + 10 * Tol); // channels interpolate alike
        Assert.InRange(rgb.Z, 7 - Tol, 7 + Tol);
    }

    [Theory]
    // Texel centres ((i + ½)/size) return that texel alone: values 0 1 / 2 3.
    [InlineData(0.25, 0.25, 0.0)]
    [InlineData(0.75, 0.25, 1.0)]
    [InlineData(0.25, 0.75, 2.0)]
    [InlineData(0.75, 0.75, 3.0)]
    // Halfway between the two top texels; a quarter of the way from texel 0 to texel 1.
    [InlineData(0.5, 0.25, 0.5)]
    [InlineData(0.375, 0.25, 0.25)]
    // The centre of the texture weighs all four equally: (0 + 1 + 2 + 3)/4.
    [InlineData(0.5, 0.5, 1.5)]
    // Seams: u = 0 and u = 1 both lie halfway between the last column and the first (wrap), so (1 + 0)/2;
    // v = 0 likewise between the bottom and top rows; the corner (0, 0) again averages all four.
    [InlineData(0.0, 0.25, 0.5)]
    [InlineData(1.0, 0.25, 0.5)]
    [InlineData(0.25, 0.0, 1.0)]
    [InlineData(0.25, 1.0, 1.0)]
    [InlineData(0.0, 0.0, 1.5)]
    [InlineData(1.0, 1.0, 1.5)]
    // A quarter texel left of the seam: ¾ of the last column (1) + ¼ of the first (0).
    [InlineData(0.875, 0.25, 0.75)]
    [InlineData(-0.125, 0.25, 0.75)]
    public void TwoByTwoMatchesHandComputedValues(double u, double v, double red) =>
        AssertRed(red, TextureSampling.Bilinear(Indexed(2, 2), u, v));

    [Theory]
    // 3×2, values 0 1 2 / 3 4 5. Column centres at u = 1/6, 1/2, 5/6; row centres at v = 1/4, 3/4.
    [InlineData(1.0 / 6, 0.25, 0.0)]
    [InlineData(0.5, 0.25, 1.0)]
    [InlineData(5.0 / 6, 0.75, 5.0)]
    // u = 0 and u = 1: halfway between column 2 and column 0 (wrap), not an extrapolation of the row.
    [InlineData(0.0, 0.25, 1.0)]  // (2 + 0)/2
    [InlineData(1.0, 0.25, 1.0)]
    [InlineData(0.0, 0.75, 4.0)]  // (5 + 3)/2
    // v = 0: halfway between the bottom row and the top row (wrap): (4 + 1)/2.
    [InlineData(0.5, 0.0, 2.5)]
    // Corner: the four texels (2, 1), (0, 1), (2, 0), (0, 0) equally: (5 + 3 + 2 + 0)/4.
    [InlineData(0.0, 0.0, 2.5)]
    // Inside the texel-centre lattice the values are the affine function x + 3y of the continuous texel
    // coordinates x = 3u − ½, y = 2v − ½, which bilinear interpolation reproduces exactly.
    [InlineData(0.4, 0.6, 0.7 + 3 * 0.7)]
    [InlineData(0.7, 0.3, 1.6 + 3 * 0.1)]
    public void ThreeByTwoMatchesHandComputedValues(double u, double v, double red) =>
        AssertRed(red, TextureSampling.Bilinear(Indexed(3, 2), u, v));

    [Fact]
    public void SamplingRepeatsWithPeriodOneInBothDirections()
    {
        TextureDesc t = Indexed(3, 2);
        var rng = new Random(5);
        for (int i = 0; i < 200; i++)
        {
            double u = rng.NextDouble(), v = rng.NextDouble();
            Double3 a = TextureSampling.Bilinear(t, u, v);
            // Shifts by whole numbers move u·width by multiples of the width; the shifted coordinates round
            // differently (|u| up to 4 loses ≈ 2 bits), so the results agree to ≈ 1e-15·(value range 5).
            Double3 b = TextureSampling.Bilinear(t, u + 3, v - 2);
            Assert.True((a - b).Length() < 1e-12, $"u={u} v={v}: {a} vs {b}");
        }
    }

    [Fact]
    public void NonFiniteCoordinatesReturnTheFirstTexelInsteadOfThrowing() =>
        AssertRed(0.0, TextureSampling.Bilinear(Indexed(3, 2), double.NaN, 0.5));
}
