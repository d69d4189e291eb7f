using System;
using XPrimeRay.RendererCore.Sampling;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Sampling;

public class FilterSamplerTests
{
    /// <summary>Simpson's rule of g over [a, b] with n (even) panels: the independent quadrature oracle.</summary>
    private static double Simpson(Func<double, double> g, double a, double b, int n = 20000)
    {
        double h = (b - a) / n, sum = g(a) + g(b);
        for (int i = 1; i < n; i++) sum += g(a + i * h) * (i % 2 == 1 ? 4 : 2);
        return sum * h / 3;
    }

    /// <summary>
    /// The sampled density is ∝ |f₁|: moments of the offsets drawn at a fine uniform grid of u (a quadrature through the
    /// inverse CDF) equal ∫xᵏ|f₁| / ∫|f₁| by Simpson's rule, and the mean sign equals ∫f₁ / ∫|f₁|. The table's
    /// piecewise-linear |f₁| on 1024 bins errs by O(h²) ≈ (4/1024)² × max|f″|/12 ≈ 1e-5 in the moments; the u-grid
    /// midpoint rule (10⁵ points) adds ~1e-10. Tolerance 1e-4 (absolute, moments of order 0.1–0.5).
    /// </summary>
    [Theory]
    [InlineData(FilterKind.Gaussian, 1.5)]
    [InlineData(FilterKind.Mitchell, 2.0)]
    [InlineData(FilterKind.Mitchell, 1.0)]
    [InlineData(FilterKind.Box, 0.5)]
    public void OffsetsFollowTheFilter(FilterKind kind, double radius)
    {
        var filter = new PixelFilter(kind, radius);
        var sampler = new FilterSampler(filter);
        const int N = 100_000;
        double m1 = 0, m2 = 0, m4 = 0, signs = 0;
        for (int i = 0; i < N; i++)
        {
            double x = sampler.Sample((i + 0.5) / N, out double sign);
            Assert.InRange(x, -radius, radius);
            m1 += x; m2 += x * x; m4 += x * x * x * x; signs += sign;
        }
        double norm = Simpson(x => Math.Abs(filter.Evaluate(x)), -radius, radius);
        Assert.Equal(0, m1 / N, 4);
        Assert.Equal(Simpson(x => x * x * Math.Abs(filter.Evaluate(x)), -radius, radius) / norm, m2 / N, 4);
        Assert.Equal(Simpson(x => Math.Pow(x, 4) * Math.Abs(filter.Evaluate(x)), -radius, radius) / norm, m4 / N, 4);
        double signMean = Simpson(filter.Evaluate, -radius, radius) / norm;
        Assert.Equal(signMean, signs / N, 4);
        Assert.Equal(signMean, sampler.SignMean1D, 4);
    }

    [Fact]
    public void MitchellHasNegativeLobesAndTheGaussianNone()
    {
        // Mitchell–Netravali B = C = ⅓ at t = 1.5 (x = 1.5 for radius 2): (−7·3.375 + 36·2.25 − 60·1.5 + 32)/18 < 0.
        Assert.True(new PixelFilter(FilterKind.Mitchell, 2).Evaluate(1.5) < 0);
        Assert.Equal(8.0 / 9, new PixelFilter(FilterKind.Mitchell, 2).Evaluate(0), 12); // (6 − 2B)/6
        Assert.True(new FilterSampler(new PixelFilter(FilterKind.Mitchell, 2)).SignMean1D < 1);
        Assert.Equal(1, new FilterSampler(new PixelFilter(FilterKind.Gaussian, 1.5)).SignMean1D);
        Assert.Equal(0, new PixelFilter(FilterKind.Gaussian, 1.5).Evaluate(1.5), 15);
    }
}
