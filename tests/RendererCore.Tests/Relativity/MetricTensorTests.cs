using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>Metric inverses, analytic ∂g and Christoffels against finite differences of g_μν itself.</summary>
public class MetricTensorTests
{
    private static IEnumerable<Vector4d> SamplePoints(int seed, bool spherical)
    {
        var rng = new Random(seed);
        for (int i = 0; i < 12; i++)
        {
            if (spherical)
                yield return new Vector4d(rng.NextDouble(), 3 + 20 * rng.NextDouble(), 0.2 + 2.7 * rng.NextDouble(), 6 * rng.NextDouble());
            else
                yield return new Vector4d(rng.NextDouble(), 8 * rng.NextDouble() - 4, 8 * rng.NextDouble() - 4, 8 * rng.NextDouble() - 4);
        }
    }

    /// <summary>Central differences of Metric(): truncation O(h²·g''') ≈ 1e-10 and rounding ε/h ≈ 1e-11 at h = 1e-5.</summary>
    internal static MetricDerivative4 FiniteDifference<TMetric>(TMetric m, in Vector4d x) where TMetric : struct, IMetricField
    {
        const double h = 1e-5;
        MetricDerivative4 d = default;
        for (int a = 0; a < 4; a++)
        {
            Vector4d xp = x, xm = x;
            xp[a] += h; xm[a] -= h;
            m.Metric(in xp, out Metric4 gp);
            m.Metric(in xm, out Metric4 gm);
            for (int p = 0; p < 10; p++) d[a, p] = (gp.C[p] - gm.C[p]) / (2 * h);
        }
        return d;
    }

    /// <summary>Γ^μ_αβ from the textbook sum with full index loops (independent of GeodesicMath's packing).</summary>
    private static double ReferenceGamma(in Metric4 inv, in MetricDerivative4 d, int mu, int a, int b)
    {
        double s = 0;
        for (int nu = 0; nu < 4; nu++) s += inv[mu, nu] * 0.5 * (d[a, nu, b] + d[b, nu, a] - d[nu, a, b]);
        return s;
    }

    private static void CheckMetric<TMetric>(TMetric m, bool spherical, int seed) where TMetric : struct, IMetricField
    {
        foreach (Vector4d x in SamplePoints(seed, spherical))
        {
            if (m.IsInsideHorizon(in x, 0.05)) continue;
            m.MetricDerivatives(in x, out Metric4 g, out Metric4 inv, out MetricDerivative4 dg);
            m.Metric(in x, out Metric4 g2);
            m.InverseMetric(in x, out Metric4 inv2);
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++)
                {
                    double prod = 0;
                    for (int c = 0; c < 4; c++) prod += g[i, c] * inv[c, j];
                    // g·g⁻¹ = I to rounding of O(10) products of O(10) entries.
                    Assert.True(Math.Abs(prod - (i == j ? 1 : 0)) < 1e-12, $"g·g⁻¹ [{i},{j}] = {prod} at {x}");
                    Assert.Equal(g[i, j], g2[i, j], 1e-14);
                    Assert.Equal(inv[i, j], inv2[i, j], 1e-12);
                }

            MetricDerivative4 fd = FiniteDifference(m, in x);
            for (int a = 0; a < 4; a++)
                for (int p = 0; p < 10; p++)
                    Assert.True(Math.Abs(dg[a, p] - fd[a, p]) < 1e-7 * (1 + Math.Abs(fd[a, p])),
                        $"∂_{a} g[{p}] analytic {dg[a, p]} vs FD {fd[a, p]} at {x}");

            m.Christoffel(in x, out Christoffel4 gamma);
            for (int mu = 0; mu < 4; mu++)
                for (int a = 0; a < 4; a++)
                    for (int b = 0; b < 4; b++)
                    {
                        double reference = ReferenceGamma(in inv, in fd, mu, a, b);
                        Assert.True(Math.Abs(gamma[mu, a, b] - reference) < 1e-6 * (1 + Math.Abs(reference)),
                            $"Γ^{mu}_{a}{b} = {gamma[mu, a, b]} vs FD {reference} at {x}");
                    }

            // The Γ-free acceleration must equal −Γkk.
            var k = new Vector4d(1.3, -0.4, 0.7, 0.2);
            Vector4d direct = m.GeodesicAcceleration(in x, in k), viaGamma = gamma.Acceleration(in k);
            for (int mu = 0; mu < 4; mu++) Assert.Equal(viaGamma[mu], direct[mu], 1e-10);
        }
    }

    [Fact] public void KerrSchildKerr() => CheckMetric(new KerrSchildMetric(1, 0.9), false, 1);
    [Fact] public void KerrSchildSchwarzschild() => CheckMetric(KerrSchildMetric.Schwarzschild(1), false, 2);
    [Fact] public void BoyerLindquistKerr() => CheckMetric(new BoyerLindquistKerrMetric(1, 0.9), true, 3);
    [Fact] public void CartesianBoyerLindquistKerr() => CheckMetric(new CartesianBoyerLindquistKerrMetric(1, 0.9), false, 8);
    [Fact] public void CartesianBoyerLindquistNearExtremalKerr() => CheckMetric(new CartesianBoyerLindquistKerrMetric(1, 0.999), false, 9);
    [Fact] public void SchwarzschildCoordinates() => CheckMetric(new SchwarzschildMetric(1), true, 4);
    [Fact] public void EllisWormhole() => CheckMetric(new MorrisThorneMetric<EllisProfile>(new EllisProfile(1.5)), true, 5);

    [Fact]
    public void InterstellarWormholeOutsideAndInsideTheCylinder()
    {
        var m = new MorrisThorneMetric<InterstellarProfile>(new InterstellarProfile(1, 2, 0.5));
        CheckMetric(m, true, 6);
        // Points with |ℓ| < a sit on the flat cylinder: r = ρ, r' = 0 exactly.
        double r = m.Profile.Radius(1.2, out double drdl);
        Assert.Equal(1.0, r);
        Assert.Equal(0.0, drdl);
    }

    [Fact]
    public void ChristoffelsOfSchwarzschildCoordinatesMatchTheGenericFormula()
    {
        // The hand-written closed forms vs Γ assembled from analytic ∂g: two independent derivations.
        var m = new SchwarzschildMetric(1);
        foreach (Vector4d x in SamplePoints(7, true))
        {
            m.MetricDerivatives(in x, out _, out Metric4 inv, out MetricDerivative4 dg);
            GeodesicMath.Christoffel(in inv, in dg, out Christoffel4 generic);
            m.Christoffel(in x, out Christoffel4 closed);
            for (int i = 0; i < 40; i++) Assert.Equal(generic.C[i], closed.C[i], 1e-12);
        }
    }

    [Fact]
    public void KerrSchildAndBoyerLindquistAgreeOnInvariants()
    {
        // g^tt is not invariant, but g_tt = g(∂_t, ∂_t) is: ∂_t is the same Killing field in both charts.
        // Point: BL (r, θ, φ) ↔ KS x + iy = (r + ia) sinθ e^{iφ̃}, z = r cosθ (φ̃ offset irrelevant for g_tt).
        var ks = new KerrSchildMetric(1, 0.7);
        var bl = new BoyerLindquistKerrMetric(1, 0.7);
        double r = 4.3, th = 1.1, ph = 0.4, a = 0.7;
        var xks = new Vector4d(0, Math.Sin(th) * (r * Math.Cos(ph) - a * Math.Sin(ph)),
            Math.Sin(th) * (r * Math.Sin(ph) + a * Math.Cos(ph)), r * Math.Cos(th));
        Assert.Equal(r, ks.RadiusAt(xks[1], xks[2], xks[3]), 1e-13);
        ks.Metric(in xks, out Metric4 gks);
        bl.Metric(new Vector4d(0, r, th, ph), out Metric4 gbl);
        Assert.Equal(gbl[0, 0], gks[0, 0], 1e-13);
        // ∂_φ = x∂_y − y∂_x in KS (the KS azimuth shift depends on r only): g(∂_t, ∂_φ) and g(∂_φ, ∂_φ) agree too.
        var phiKs = new Vector4d(0, -xks[2], xks[1], 0);
        var tKs = new Vector4d(1, 0, 0, 0);
        Assert.Equal(gbl[0, 3], gks.Dot(in tKs, in phiKs), 1e-12);
        Assert.Equal(gbl[3, 3], gks.Norm(in phiKs), 1e-11);
    }
}
