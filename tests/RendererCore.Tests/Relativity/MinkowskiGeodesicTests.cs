using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>Flat spacetime: geodesics are straight lines x(λ) = x0 + λk.</summary>
public class MinkowskiGeodesicTests
{
    /// <summary>Flat space in spherical coordinates as a Morris–Thorne "wormhole" with r(ℓ) = ℓ (ℓ &gt; 0 only).</summary>
    private readonly struct FlatProfile : IWormholeProfile
    {
        public double Radius(double l, out double drdl) { drdl = 1; return l; }
        public void RadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
            SphericalEmbedding.RadiusBounds(lo, hi, out radius, out slope, out bend);
        public double Redshift(double l, out double dphidl) { dphidl = 0; return 0; }
    }

    [Fact]
    public void CartesianGeodesicIsAStraightLine()
    {
        var m = new MinkowskiMetric();
        var start = new RayState4(new Vector4d(0, 1, -2, 3), new Vector4d(1, 0.6, 0, -0.8));
        RayState4 end = GeodesicTestKit.Integrate(m, start, 1e-10, s => s.Lambda >= 500, out _);
        for (int mu = 0; mu < 4; mu++)
            Assert.Equal(start.X[mu] + end.Lambda * start.K[mu], end.X[mu], 1e-12 * (1 + Math.Abs(end.X[mu])));
    }

    [Fact]
    public void SphericalChartOfFlatSpaceAlsoGivesAStraightLineInTheScene()
    {
        // A non-trivial check of the spherical Christoffels and the scene embedding: every Γ is non-zero here,
        // yet the embedded path must be the straight line through the start point with the start direction.
        var m = new MorrisThorneMetric<FlatProfile>(default);
        double r0 = 10, th0 = 1.0, ph0 = 0.3;
        var x0 = new Vector4d(0, r0, th0, ph0);
        // Cartesian direction u = (−0.6, 0.48, 0.64) (unit) pulled back to (ṙ, θ̇, φ̇) by the spherical Jacobian.
        var u = new Double3(-0.6, 0.48, 0.64);
        (double st, double ct) = Math.SinCos(th0);
        (double sp, double cp) = Math.SinCos(ph0);
        var er = new Double3(st * cp, st * sp, ct);
        var eth = new Double3(ct * cp, ct * sp, -st);
        var eph = new Double3(-sp, cp, 0);
        var k = new Vector4d(1, Double3.Dot(u, er), Double3.Dot(u, eth) / r0, Double3.Dot(u, eph) / (r0 * st));
        Double3 p0 = m.ToScene(in x0, out _);
        double worst = 0;
        GeodesicTestKit.Integrate(m, new RayState4(in x0, in k), 1e-12, s => s.Lambda >= 25, out _,
            s =>
            {
                Double3 expected = p0 + u * s.Lambda;
                worst = Math.Max(worst, (m.ToScene(in s.X, out _) - expected).Length());
            });
        // DOPRI5 tol 1e-12 over λ = 25 passing r_min ≈ 5.4: deviation from the line ≲ 1e-10 (bound 1e-9).
        Assert.True(worst < 1e-9, $"max deviation {worst:E2}");
    }
}
