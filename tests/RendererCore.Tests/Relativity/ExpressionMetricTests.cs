using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>User metrics from formulas: exact-gradient Christoffels against the hand-derived Kerr–Schild ones.</summary>
public class ExpressionMetricTests
{
    /// <summary>The Kerr–Schild Kerr metric written out as ten formulas over t, x, y, z.</summary>
    private static string[] KerrSchildFormulas(double mass, double spin)
    {
        string a = spin.ToString("R"), a2 = (spin * spin).ToString("R"), m = mass.ToString("R");
        string w = $"(x^2+y^2+z^2-{a2})";
        string r = $"sqrt(0.5*({w}+sqrt({w}^2+4*{a2}*z^2)))";
        string f = $"(2*{m}*{r}^3/({r}^4+{a2}*z^2))";
        string s = $"({r}^2+{a2})";
        string[] l = ["1", $"(({r}*x+{a}*y)/{s})", $"(({r}*y-{a}*x)/{s})", $"(z/{r})"];
        string[] result = new string[10];
        for (int mu = 0; mu < 4; mu++)
            for (int nu = mu; nu < 4; nu++)
            {
                string eta = mu != nu ? "0" : mu == 0 ? "-1" : "1";
                result[SymmetricIndex.Of(mu, nu)] = $"{eta}+{f}*{l[mu]}*{l[nu]}";
            }
        return result;
    }

    [Theory]
    [InlineData(1.0, 0.9)]
    [InlineData(1.0, 0.0)]
    [InlineData(2.0, -1.5)]
    public void ChristoffelsMatchAnalyticKerrSchild(double mass, double spin)
    {
        var user = new ExpressionMetric(KerrSchildFormulas(mass, spin), horizonRadius: 0);
        var exact = new KerrSchildMetric(mass, spin);
        var rng = new Random(11);
        int compared = 0;
        for (int i = 0; i < 40; i++)
        {
            var x = new Vector4d(rng.NextDouble(), 16 * rng.NextDouble() - 8, 16 * rng.NextDouble() - 8, 16 * rng.NextDouble() - 8);
            if (exact.IsInsideHorizon(in x, 0.1)) continue;
            compared++;
            user.Christoffel(in x, out Christoffel4 gu);
            exact.Christoffel(in x, out Christoffel4 ge);
            user.Metric(in x, out Metric4 mu);
            exact.Metric(in x, out Metric4 me);
            // Same closed form, different evaluation order; numeric adjugate inverse vs exact KS inverse:
            // agreement to ~1e-13 relative, checked at 1e-10 to leave room for the inverse's conditioning.
            for (int p = 0; p < 10; p++) Assert.Equal(me.C[p], mu.C[p], 1e-13);
            for (int c = 0; c < 40; c++)
                Assert.True(Math.Abs(gu.C[c] - ge.C[c]) < 1e-10 * (1 + Math.Abs(ge.C[c])),
                    $"Γ[{c}] user {gu.C[c]} vs analytic {ge.C[c]} at {x}");
        }
        Assert.True(compared > 20);
    }

    [Fact]
    public void SingularMetricGivesNonFiniteAcceleration()
    {
        // g = diag(0, 1, 1, 1) is singular everywhere: the transport must see NaN, not a silent zero force.
        var user = new ExpressionMetric(["0", "0", "0", "0", "1", "0", "0", "1", "0", "1"]);
        Vector4d a = user.GeodesicAcceleration(new Vector4d(0, 1, 2, 3), new Vector4d(1, 1, 0, 0));
        Assert.False(a.IsFinite());
    }
}
