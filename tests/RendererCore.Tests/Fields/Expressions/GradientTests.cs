using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Fields.Expressions;

public class GradientTests
{
    public static IEnumerable<object[]> Samples => SampleFormula.All.Select(s => new object[] { s.Formula });

    [Theory]
    [MemberData(nameof(Samples))]
    public void GradientMatchesCentralDifferencesOfTheReferenceEvaluator(string formula)
    {
        var sample = SampleFormula.Named(formula);
        var compiled = CompiledIndexExpression.Compile(sample.Formula);
        const double h = 1e-5;
        foreach (Double3 p in sample.Points(40, seed: 17))
        {
            compiled.Evaluate(p, out Double3 gradient);
            for (int axis = 0; axis < 3; axis++)
            {
                Double3 step = axis == 0 ? new(h, 0, 0) : axis == 1 ? new(0, h, 0) : new(0, 0, h);
                double difference = (ReferenceEvaluator.EvaluateIndex(sample.Formula, p + step)
                                   - ReferenceEvaluator.EvaluateIndex(sample.Formula, p - step)) / (2 * h);
                // Central differences err by h²/6·|f'''| (truncation) + ~ε·|f|/h (rounding). In these boxes |f'''| < 1e3
                // and |f| < 1e2, so the error is below 1.7e-8 + 2.2e-9 (observed ≤ 7e-10); 1e-7·(1 + |g|) keeps a 5×
                // margin over the bound while any wrong rule (a lost factor, sign or chain term) is off by O(|g|).
                Assert.True(Math.Abs(difference - gradient[axis]) <= 1e-7 * (1 + Math.Abs(gradient[axis])),
                    $"{sample.Formula} at {p}, axis {axis}: exact {gradient[axis]:R}, differences {difference:R}");
            }
        }
    }

    [Fact]
    public void SchwarzschildLikeIndexMatchesHandDerivedGradient()
    {
        // n = (1+u)³/(1−u), u = 0.5/r: dn/du = (1+u)²(4−2u)/(1−u)², du/dr = −0.5/r², ∂r/∂x_i = x_i/r.
        var compiled = CompiledIndexExpression.Compile("(1 + 0.5/r)^3 / (1 - 0.5/r)");
        foreach (Double3 p in SampleFormula.All[0].Points(50, seed: 3))
        {
            double n = compiled.Evaluate(p, out Double3 gradient);
            double r = p.Length(), u = 0.5 / r;
            double dndr = (1 + u) * (1 + u) * (4 - 2 * u) / ((1 - u) * (1 - u)) * (-0.5 / (r * r));
            Double3 expected = p * (dndr / r);
            // Both sides are ~20 correctly rounded operations on a well-conditioned expression (1 − u ≥ 0.5 here),
            // so they agree to a few ulps; 1e-13 relative is ~450 ulp of slack.
            Assert.True((gradient - expected).Length() <= 1e-13 * expected.Length(), $"{p}: {gradient} vs {expected}");
            Assert.True(Math.Abs(n - Math.Pow(1 + u, 3) / (1 - u)) <= 1e-14 * n);
        }
    }

    [Fact]
    public void LuneburgGradientMatchesClosedForm()
    {
        var compiled = CompiledIndexExpression.Compile("sqrt(2 - r^2)");
        foreach (Double3 p in SampleFormula.All[2].Points(50, seed: 5))
        {
            compiled.Evaluate(p, out Double3 gradient);
            Double3 expected = p * (-1 / Math.Sqrt(2 - p.LengthSquared()));
            // ∇√(2−r²) = −p/√(2−r²); a handful of operations with 2 − r² ≥ 1.25, so a few ulps apart (1e-13 is ample).
            Assert.True((gradient - expected).Length() <= 1e-13 * expected.Length() + 1e-300, $"{p}: {gradient} vs {expected}");
        }
    }

    [Fact]
    public void GeneralPowerUsesBothLogAndPowerRules()
    {
        // d/dx x^y = y·x^(y−1), d/dy x^y = x^y·ln x.
        var f = ExpressionCompiler.Compile("x^y", ["x", "y"]);
        Span<double> partials = stackalloc double[2];
        double value = f.Evaluate([1.7, 2.3], partials);
        Assert.Equal(Math.Pow(1.7, 2.3), value, 15);
        // One rounding step apart in each of a few operations: 1e-14 relative.
        Assert.True(Math.Abs(partials[0] - 2.3 * Math.Pow(1.7, 1.3)) <= 1e-14 * partials[0]);
        Assert.True(Math.Abs(partials[1] - Math.Pow(1.7, 2.3) * Math.Log(1.7)) <= 1e-14 * partials[1]);
    }

    [Theory]
    [InlineData("sqrt(2 - r^2)", 0, 0, 0)]
    [InlineData("1 + 0.1*x + r^2", 0.1, 0, 0)]
    [InlineData("r", 0, 0, 0)]
    [InlineData("1 + 0.5/r", 0, 0, 0)]
    [InlineData("1 + 0.2*y + exp(-r)", 0, 0.2, 0)]
    public void ContributionThroughRIsZeroAtTheOrigin(string formula, double gx, double gy, double gz)
    {
        CompiledIndexExpression.Compile(formula).Evaluate(Double3.Zero, out Double3 gradient);
        // Exact: the r-share is defined as 0 there, and the direct partials are exact constants.
        Assert.Equal(new Double3(gx, gy, gz), gradient);
    }

    [Fact]
    public void MinAndMaxFollowTheActiveBranchEvenWithVeryDifferentSlopes()
    {
        // A blended (a'+b' ∓ sign·(a'−b'))/2 rule would return 0 here by cancellation; the exact answer is 1.
        var f = ExpressionCompiler.Compile("min(x, 1e20*y)", ["x", "y"]);
        Span<double> partials = stackalloc double[2];
        f.Evaluate([0.5, 1], partials);
        Assert.Equal(1.0, partials[0]);
        Assert.Equal(0.0, partials[1]);
        f.Evaluate([0.5, -1], partials);
        Assert.Equal(0.0, partials[0]);
        Assert.Equal(1e20, partials[1]);
    }
}
