using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Fields.Expressions;

public class CompiledEvaluationTests
{
    private static readonly string[] Xyzr = ["x", "y", "z", "r"];

    public static IEnumerable<object[]> Samples => SampleFormula.All.Select(s => new object[] { s.Formula });

    [Theory]
    [MemberData(nameof(Samples))]
    public void CompiledValueEqualsTreeWalkingReference(string formula)
    {
        var sample = SampleFormula.Named(formula);
        var compiled = CompiledIndexExpression.Compile(sample.Formula);
        ExprNode raw = ExpressionCompiler.Parse(sample.Formula, Xyzr);
        foreach (Double3 p in sample.Points(100, seed: 29))
        {
            double expected = ReferenceEvaluator.Evaluate(raw, ReferenceEvaluator.IndexVariables(p));
            double actual = compiled.Evaluate(p, out _);
            // The compiled code differs from the oracle only by integer powers done as multiplications (≤ |n| ulp for
            // the |n| ≤ 4 used here, vs Math.Pow's ≤ 1 ulp) — constant folding and the simplifier's rewrites are exact —
            // and the sample boxes keep every formula's condition number below ~10: ≤ 40 ulp ≈ 9e-15 (observed 3e-16).
            Assert.True(Math.Abs(actual - expected) <= 1e-14 * Math.Max(1, Math.Abs(expected)),
                $"{sample.Formula} at {p}: compiled {actual:R}, reference {expected:R}");
        }
    }

    [Theory]
    [MemberData(nameof(Samples))]
    public void CompiledPartialsEqualReferenceEvaluationOfTheDerivativeTrees(string formula)
    {
        var sample = SampleFormula.Named(formula);
        // Checks the compiler (sharing, power fast path, stores) apart from the differentiator: r is an
        // independent fourth input here, and each partial tree is walked by the oracle.
        var compiled = ExpressionCompiler.Compile(sample.Formula, Xyzr);
        ExprNode value = Simplifier.Simplify(ExpressionCompiler.Parse(sample.Formula, Xyzr));
        ExprNode[] partialTrees = Enumerable.Range(0, 4).Select(i => Differentiator.Differentiate(value, i)).ToArray();
        Span<double> partials = stackalloc double[4];
        foreach (Double3 p in sample.Points(50, seed: 31))
        {
            double[] vars = ReferenceEvaluator.IndexVariables(p);
            compiled.Evaluate(vars, partials);
            for (int i = 0; i < 4; i++)
            {
                double expected = ReferenceEvaluator.Evaluate(partialTrees[i], vars);
                // Same trees, same operation order; only integer powers differ by a few ulps (see above). Derivative
                // trees subtract nearly equal terms more often than values do, so allow 10× more (observed 4e-16).
                Assert.True(Math.Abs(partials[i] - expected) <= 1e-13 * Math.Max(1, Math.Abs(expected)),
                    $"{sample.Formula} at {p}, partial {Xyzr[i]}: compiled {partials[i]:R}, reference {expected:R}");
            }
        }
    }

    [Fact]
    public void LuneburgValueEqualsDirectMath()
    {
        var compiled = CompiledIndexExpression.Compile("sqrt(2 - r^2)");
        foreach (Double3 p in SampleFormula.All[2].Points(200, seed: 7))
        {
            double r = Math.Sqrt(p.X * p.X + p.Y * p.Y + p.Z * p.Z);
            double expected = Math.Sqrt(2 - r * r);
            // r^2 compiles to r*r, so the operations are identical; the brief's 1e-15 relative still allows an ulp.
            Assert.True(Math.Abs(compiled.Evaluate(p, out _) - expected) <= 1e-15 * expected);
        }
    }

    [Fact]
    public void GenericCompilerHandlesOtherVariableLists()
    {
        var f = ExpressionCompiler.Compile("t*x^2 + sin(y)*z - exp(t*z)", ["t", "x", "y", "z"]);
        Assert.Equal(["t", "x", "y", "z"], f.Variables);
        Span<double> partials = stackalloc double[4];
        var random = new Random(11);
        for (int k = 0; k < 50; k++)
        {
            double t = random.NextDouble() * 2 - 1, x = random.NextDouble() * 2 - 1;
            double y = random.NextDouble() * 2 - 1, z = random.NextDouble() * 2 - 1;
            double value = f.Evaluate([t, x, y, z], partials);
            double etz = Math.Exp(t * z);
            double[] expected = [x * x - z * etz, 2 * t * x, Math.Cos(y) * z, Math.Sin(y) - t * etz];
            // Closed forms of a few operations each on O(1) values; 1e-14 absolute is ~50 ulp at this scale.
            Assert.True(Math.Abs(value - (t * x * x + Math.Sin(y) * z - etz)) <= 1e-14);
            for (int i = 0; i < 4; i++)
                Assert.True(Math.Abs(partials[i] - expected[i]) <= 1e-14, $"partial {i}: {partials[i]:R} vs {expected[i]:R}");
        }
    }

    [Fact]
    public void EvaluateRejectsShortSpans()
    {
        var f = ExpressionCompiler.Compile("x + y", ["x", "y"]);
        Assert.Throws<ArgumentException>(() => f.Evaluate([1.0], new double[2]));
        Assert.Throws<ArgumentException>(() => f.Evaluate([1.0, 2.0], new double[1]));
    }

    [Fact]
    public void EvaluateDoesNotAllocate()
    {
        var index = CompiledIndexExpression.Compile("(1 + 0.5/r)^3 / (1 - 0.5/r) + 0.1*atan2(y, x)");
        var generic = ExpressionCompiler.Compile("t*x^2 + sin(y)*z", ["t", "x", "y", "z"]);
        // The window measures only this thread's allocations (GC.GetAllocatedBytesForCurrentThread), so parallel tests
        // cannot leak into it. What used to leak in under load was the runtime itself: the measured loop sat in this
        // method's tier-0 body, so on-stack replacement and the callees' tier-up happened inside the window. Now the
        // loop is one fully optimised method (no tiering, no OSR), warmed up with the same calls it measures, and the
        // smallest of three windows counts: an allocation per evaluation would show in every window (10 000 of them
        // each), a one-off runtime event in at most one.
        double sink = 0;
        for (int warm = 0; warm < 50; warm++) sink += Evaluations(index, generic, 200);
        long fewest = long.MaxValue;
        for (int window = 0; window < 3 && fewest > 0; window++)
        {
            long before = GC.GetAllocatedBytesForCurrentThread();
            sink += Evaluations(index, generic, 10_000);
            fewest = Math.Min(fewest, GC.GetAllocatedBytesForCurrentThread() - before);
        }
        Assert.True(double.IsFinite(sink));
        Assert.Equal(0, fewest);
    }

    [System.Runtime.CompilerServices.MethodImpl(System.Runtime.CompilerServices.MethodImplOptions.AggressiveOptimization |
        System.Runtime.CompilerServices.MethodImplOptions.NoInlining)]
    private static double Evaluations(CompiledIndexExpression index, CompiledFunction generic, int count)
    {
        // Filled element by element: `stackalloc double[] { … }` with an initializer allocated 72 bytes per call here.
        Span<double> vars = stackalloc double[4];
        vars[0] = 0.3; vars[1] = 1.1; vars[2] = -0.4; vars[3] = 0.9;
        Span<double> partials = stackalloc double[4];
        double sink = 0;
        for (int i = 0; i < count; i++)
        {
            sink += index.Evaluate(new Double3(1 + i * 1e-4, 2, 3), out Double3 g) + g.X;
            vars[0] = i * 1e-4;
            sink += generic.Evaluate(vars, partials) + partials[0];
        }
        return sink;
    }

    [Theory]
    [InlineData("1.5", 1.5)]
    [InlineData("2*pi", 2 * Math.PI)]
    [InlineData("e^2 - 1", 6.38905609893065)]
    public void ConstantFormulasHaveZeroGradient(string formula, double expected)
    {
        double n = CompiledIndexExpression.Compile(formula).Evaluate(new Double3(0.3, -2, 5), out Double3 gradient);
        // Folded with the same double operations as written; e^2 − 1 is compared at its printed 15 digits.
        Assert.Equal(expected, n, 14);
        Assert.Equal(Double3.Zero, gradient);
    }

    [Fact]
    public void SourceIsKept()
    {
        const string formula = "1.5 + 0.1*y";
        Assert.Equal(formula, CompiledIndexExpression.Compile(formula).Source);
        Assert.Equal(formula, ExpressionCompiler.Compile(formula, Xyzr).Source);
    }
}
