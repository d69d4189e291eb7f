using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary><see cref="WormholeChart{TProfile}"/> as an <see cref="IChartMap"/>: round trips and the throat map.</summary>
public class WormholeChartTests
{
    private static readonly WormholeChart<CompactFlareProfile> Chart = new(AtlasTestKit.Flare, double.NaN,
        new MouthPlacement(0, Affine3.FromTrs(new Double3(3, -2, 1), new Double3(10, 20, 30), Double3.One), 2),
        new MouthPlacement(1, Affine3.FromTrs(new Double3(-5, 4, 0), new Double3(-40, 0, 70), Double3.One), 0.5));

    [Fact]
    public void WorldToChartAndBackIsTheIdentity()
    {
        var rng = new Random(7);
        double worst = 0, worstDirection = 0;
        for (int i = 0; i < 2000; i++)
        {
            int side = i % 2 == 0 ? 1 : -1;
            MouthPlacement mouth = Chart.Mouth(side);
            // Points of the ball outside the throat (r from just above ρ to R), away from the chart's poles.
            double r = 1 + 1e-3 + rng.NextDouble() * (Chart.MouthRadius - 1 - 1e-3), z = rng.NextDouble() * 1.8 - 0.9, phi = rng.NextDouble() * 2 * Math.PI;
            var local = new Double3(Math.Sqrt(1 - z * z) * Math.Cos(phi), Math.Sqrt(1 - z * z) * Math.Sin(phi), z) * r;
            Double3 world = mouth.PointToWorld(local);
            Vector4d x = Chart.WorldToChart(world, side);
            Double3 back = Chart.ChartToWorld(in x, out int backSide);
            Assert.Equal(side, backSide);
            worst = Math.Max(worst, (back - world).Length() / mouth.Scale);
            var d = new Double3(rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5).Normalized();
            Vector4d k = Chart.DirectionToChart(in x, d);
            Chart.Metric.Metric(in x, out Metric4 g);
            Assert.True(Math.Abs(g.Norm(in k)) < 1e-14, $"not null: g(k,k) = {g.Norm(in k)}");
            worstDirection = Math.Max(worstDirection, (Chart.DirectionToWorld(in x, in k, out _) - d).Length());
        }
        // The bar, 1e-12 (chart lengths). The point map inverts r(ℓ) by Newton on the flare polynomial, whose slope
        // vanishes at the throat end: r ≥ ρ + 1e-3 keeps t ≥ 0.03, where an r rounding of 1e-16 stays a 1e-13 ℓ error.
        Assert.True(worst < 1e-12, $"point round trip off by {worst:E2}");
        Assert.True(worstDirection < 1e-14, $"direction round trip off by {worstDirection:E2}");
    }

    [Fact]
    public void ThroatMapIsAnInvolutiveIsometry()
    {
        var s = new RayState4(new Vector4d(0, 0.3, 1.1, -0.4), new Vector4d(-1, 0.5, 0.2, 0.3));
        RayState4 m = Chart.MapThroughThroat(in s), back = Chart.MapThroughThroat(in m);
        for (int i = 0; i < 4; i++)
        {
            Assert.Equal(s.X[i], back.X[i]);
            Assert.Equal(s.K[i], back.K[i]);
        }
        Chart.Metric.Metric(in s.X, out Metric4 g);
        Chart.Metric.Metric(in m.X, out Metric4 gm);
        // r(ℓ) = r(−ℓ): the norm is the same in both mouths' charts.
        Assert.Equal(g.Norm(in s.K), gm.Norm(in m.K), 15);
        Assert.True(Chart.IsThroatCrossing(in s, in m, out int side) && side == -1);
        Assert.False(Chart.IsThroatCrossing(in s, in s, out _));
    }

    [Fact]
    public void MouthRadiusInsideTheFlareOrMissingForEllisIsAnError()
    {
        var a = MouthPlacement.At(0, default);
        var b = MouthPlacement.At(1, default);
        var inside = Assert.Throws<ArgumentException>(() => new WormholeChart<CompactFlareProfile>(AtlasTestKit.Flare, 1.5, a, b));
        Assert.Contains("inside the flare", inside.Message);
        var ellis = Assert.Throws<ArgumentException>(() => new WormholeChart<EllisProfile>(new EllisProfile(1), double.NaN, a, b));
        Assert.Contains("asymptotically flat", ellis.Message);
        Assert.Equal(20, new WormholeChart<EllisProfile>(new EllisProfile(1), 20, a, b).MouthRadius);
    }
}
