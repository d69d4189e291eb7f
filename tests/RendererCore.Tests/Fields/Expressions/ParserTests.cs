using XPrimeRay.RendererCore.Fields.Expressions;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Fields.Expressions;

public class ParserTests
{
    private static readonly string[] Xyzr = ["x", "y", "z", "r"];

    private static string Tree(string formula) => ExpressionCompiler.Parse(formula, Xyzr).ToString()!;

    private static double Value(string formula) =>
        ReferenceEvaluator.Evaluate(ExpressionCompiler.Parse(formula, Xyzr), [0, 0, 0, 0]);

    [Theory]
    [InlineData("-x^2", "(-(x ^ 2))")]
    [InlineData("2^3^2", "(2 ^ (3 ^ 2))")]
    [InlineData("x^y^z", "(x ^ (y ^ z))")]
    [InlineData("2^-x", "(2 ^ (-x))")]
    [InlineData("-x*y", "((-x) * y)")]
    [InlineData("--x", "(-(-x))")]
    [InlineData("+x", "x")]
    [InlineData("1 - 2 - 3", "((1 - 2) - 3)")]
    [InlineData("8/4/2", "((8 / 4) / 2)")]
    [InlineData("1 + 2*3", "(1 + (2 * 3))")]
    [InlineData("(1 + 2)*3", "((1 + 2) * 3)")]
    [InlineData("x*y^2/z", "((x * (y ^ 2)) / z)")]
    [InlineData("1 + x^2*-y", "(1 + ((x ^ 2) * (-y)))")]
    [InlineData("pow(x, 2)", "(x ^ 2)")]
    [InlineData("atan2(y, x)", "atan2(y, x)")]
    [InlineData("min(x, max(y, z))", "min(x, max(y, z))")]
    [InlineData(" sqrt ( 2 -r^2 ) ", "sqrt((2 - (r ^ 2)))")]
    public void ParsesWithConventionalPrecedence(string formula, string expected) =>
        Assert.Equal(expected, Tree(formula));

    [Theory]
    [InlineData("1e-3", 0.001)]
    [InlineData("2.5E+2", 250)]
    [InlineData(".5", 0.5)]
    [InlineData("3.", 3)]
    [InlineData("7", 7)]
    public void ReadsNumbers(string formula, double expected) => Assert.Equal(expected, Value(formula));

    [Theory]
    [InlineData("-2^2", -4)]
    [InlineData("2^3^2", 512)]
    [InlineData("(2^3)^2", 64)]
    [InlineData("2^-1", 0.5)]
    [InlineData("10 - 4 - 3", 3)]
    [InlineData("2*3 + 4*5", 26)]
    [InlineData("-3 - -2", -1)]
    public void EvaluatesPrecedenceExamples(string formula, double expected) => Assert.Equal(expected, Value(formula));

    [Fact]
    public void ConstantsAreExactDoubles()
    {
        Assert.Equal(System.Math.PI, Value("pi"));
        Assert.Equal(System.Math.E, Value("e"));
    }

    [Fact]
    public void VariablesFollowTheCallersList()
    {
        ExprNode tree = ExpressionCompiler.Parse("t + 2*z", ["t", "x", "y", "z"]);
        Assert.Equal(1 + 2 * 4, ReferenceEvaluator.Evaluate(tree, [1, 2, 3, 4]));
    }

    [Theory]
    [InlineData("2*pi*x", "(6.283185307179586 * x)")]
    [InlineData("x*0 + y", "y")]
    [InlineData("1*x + 0", "x")]
    [InlineData("x^1 - 0", "x")]
    [InlineData("y^0", "1")]
    [InlineData("--x / 1", "x")]
    [InlineData("x*2", "(2 * x)")]
    [InlineData("sqrt(4) + x", "(2 + x)")]
    public void SimplifierFoldsConstantsAndIdentities(string formula, string expected) =>
        Assert.Equal(expected, Simplifier.Simplify(ExpressionCompiler.Parse(formula, Xyzr)).ToString());

    [Theory]
    [InlineData("x*y", 0, "y")]
    [InlineData("3*x + 2", 0, "3")]
    [InlineData("x^3", 0, "(3 * (x ^ 2))")]
    [InlineData("sin(y)", 0, "0")]
    [InlineData("y*sin(x)", 1, "sin(x)")]
    [InlineData("exp(x)", 0, "exp(x)")]
    public void DerivativesComeOutSimplified(string formula, int variable, string expected)
    {
        ExprNode tree = Simplifier.Simplify(ExpressionCompiler.Parse(formula, Xyzr));
        Assert.Equal(expected, Differentiator.Differentiate(tree, variable).ToString());
    }
}
