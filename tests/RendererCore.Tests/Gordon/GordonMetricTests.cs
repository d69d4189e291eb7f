using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Gordon;

public class GordonMetricTests
{
    private static GordonMetric<BumpIndex, MediumVelocityField, FieldVolumes> Moving(VelocityProfile profile) =>
        new(new BumpIndex(0.6, new Double3(0.2, -0.1, 0.3), 1.3), new MediumVelocityField([VelocityRegion.Everywhere(profile)]));

    private static readonly VelocityProfile[] Profiles =
    [
        VelocityProfile.Uniform(new Double3(0.3, -0.4, 0.2)),
        VelocityProfile.RigidRotation(new Double3(0.1, 0.2, -0.15), new Double3(0.1, 0, -0.2)),
        VelocityProfile.Vortex(1.5, 0.7, new Double3(0.3, 0.2, 1), new Double3(0.2, 0.1, 0)),
        VelocityProfile.Expression(["0.2*sin(y)", "0.1*x*z", "0.3*cos(x + y)"]),
    ];

    private static readonly Vector4d[] Points = [new(0, 0.5, 0.7, -0.3), new(2, -0.8, 0.1, 0.9), new(-1, 0.05, -0.6, 0.4)];

    [Fact]
    public void ClosedFormInverseInvertsTheMetric()
    {
        foreach (VelocityProfile profile in Profiles)
        {
            GordonMetric<BumpIndex, MediumVelocityField, FieldVolumes> m = Moving(profile);
            foreach (Vector4d x in Points)
            {
                m.Metric(in x, out Metric4 g);
                m.InverseMetric(in x, out Metric4 inv);
                Metric4 adjugate = g.Inverse();
                // The closed form and the cofactor inverse are independent; entries are O(γ²n²) ≈ 5, so 1e-12 is
                // rounding (a few ulps times the condition of the 4×4 cofactor sums).
                for (int mu = 0; mu < 4; mu++)
                    for (int nu = 0; nu < 4; nu++)
                        Assert.Equal(adjugate[mu, nu], inv[mu, nu], 1e-12);
            }
        }
    }

    [Fact]
    public void MediumAtRestIsDiagonalWithMinusOneOverNSquared()
    {
        var m = new GordonMetric<BumpIndex, MediumVelocityField, FieldVolumes>(new BumpIndex(0.6, default, 1), MediumVelocityField.AtRest);
        var x = new Vector4d(0, 0.3, 0.2, -0.1);
        m.Metric(in x, out Metric4 g);
        double n = 1 + 0.6 * Math.Exp(-(0.09 + 0.04 + 0.01));
        // Exact arithmetic up to the rounding of exp and 1/n² (1e-15).
        Assert.Equal(-1 / (n * n), g[0, 0], 1e-15);
        Assert.Equal(1, g[1, 1], 1e-15);
        Assert.Equal(0, g[0, 1], 1e-15);
    }

    [Fact]
    public void MediumFourVelocityIsUnitTimelikeAndRestFrameIndexIsN()
    {
        // ĝ(u, u) = −1 + (1 − 1/n²)·1 = −1/n²: the medium's own light cone has speed 1/n.
        foreach (VelocityProfile profile in Profiles)
        {
            GordonMetric<BumpIndex, MediumVelocityField, FieldVolumes> m = Moving(profile);
            foreach (Vector4d x in Points)
            {
                Vector4d uLow = m.CovariantVelocity(new Double3(x[1], x[2], x[3]), out double n);
                var u = new Vector4d(-uLow[0], uLow[1], uLow[2], uLow[3]);
                m.Metric(in x, out Metric4 g);
                Assert.Equal(-1 / (n * n), g.Norm(in u), 1e-12);
            }
        }
    }

    [Fact]
    public void AnalyticDerivativesMatchCentralDifferences()
    {
        const double h = 1e-5;
        foreach (VelocityProfile profile in Profiles)
        {
            GordonMetric<BumpIndex, MediumVelocityField, FieldVolumes> m = Moving(profile);
            foreach (Vector4d x in Points)
            {
                m.MetricDerivatives(in x, out _, out _, out MetricDerivative4 dg);
                for (int a = 0; a < 4; a++)
                {
                    Vector4d plus = x, minus = x;
                    plus[a] += h; minus[a] -= h;
                    m.Metric(in plus, out Metric4 gp);
                    m.Metric(in minus, out Metric4 gm);
                    for (int p = 0; p < 10; p++)
                    {
                        double fd = (gp.C[p] - gm.C[p]) / (2 * h);
                        // Central-difference truncation h²/6·|∂³g| ≲ 1e-10·O(10) plus rounding ε·|g|/h ≈ 1e-11: 1e-8 holds with margin.
                        Assert.True(Math.Abs(fd - dg[a, p]) < 1e-8, $"{profile.Kind} ∂_{a} slot {p}: analytic {dg[a, p]} vs FD {fd}");
                    }
                }
            }
        }
    }

    [Fact]
    public void ExpressionVelocityAgreesWithTheAnalyticRotation()
    {
        // v = Ω × x with Ω = (0, 0, 0.2) is (−0.2 y, 0.2 x, 0): same field two ways, values and Jacobians exact.
        var analytic = VelocityProfile.RigidRotation(new Double3(0, 0, 0.2), default);
        var formula = VelocityProfile.Expression(["-0.2*y", "0.2*x", "0"]);
        var p = new Double3(0.7, -1.1, 0.4);
        Double3 va = analytic.At(p, out VelocityGradient ja), vf = formula.At(p, out VelocityGradient jf);
        Assert.Equal(0, (va - vf).Length(), 1e-15);
        for (int j = 0; j < 3; j++) Assert.Equal(0, (ja.Column(j) - jf.Column(j)).Length(), 1e-15);
    }

    [Fact]
    public void VortexTendsToCirculationOverTwoPiR()
    {
        // Far outside the core v_φ = Γ/(2π r)·r²/(r² + r_c²); at r = 100 r_c the exact profile is checked.
        var vortex = VelocityProfile.Vortex(2, 0.01, Double3.UnitZ, default);
        Double3 v = vortex.At(new Double3(1, 0, 5), out _);
        Assert.Equal(2 / (2 * Math.PI) / (1 + 1e-4), v.Y, 1e-14);
        Assert.Equal(0, v.X, 1e-15);
        Assert.Equal(0, v.Z, 1e-15);
    }
}
