using System;
using XPrimeRay.RendererCore.Fields.Expressions;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Fields.Expressions;

public class ExpressionErrorTests
{
    [Theory]
    [InlineData("1 + q", 5, "unknown variable 'q' at column 5; available: x, y, z, r")]
    [InlineData("foo(x)", 1, "unknown function 'foo' at column 1; available: sqrt, exp, log")]
    [InlineData("(x + 1", 7, "expected ')' at column 7 to close the '(' at column 1, but the formula ended")]
    [InlineData("sqrt(x y)", 8, "expected ')' at column 8 to close the '(' at column 5, but found 'y'; write '*'")]
    [InlineData("atan2(y)", 1, "wrong number of arguments to atan2 at column 1 (expected 2, got 1)")]
    [InlineData("min(1, 2, 3)", 1, "wrong number of arguments to min at column 1 (expected 2, got 3)")]
    [InlineData("pow(x)", 1, "wrong number of arguments to pow at column 1 (expected 2, got 1)")]
    [InlineData("sin(x, y)", 1, "wrong number of arguments to sin at column 1 (expected 1, got 2)")]
    [InlineData("1 +", 4, "unexpected end of formula at column 4")]
    [InlineData("2*(", 4, "unexpected end of formula at column 4")]
    [InlineData("", 1, "formula is empty")]
    [InlineData("   ", 1, "formula is empty")]
    [InlineData("2x", 2, "unexpected 'x' at column 2; expected an operator (+ - * / ^) or the end of the formula; write '*'")]
    [InlineData("2e", 2, "unexpected 'e' at column 2")]
    [InlineData("x)", 2, "unexpected ')' at column 2; it has no matching '('")]
    [InlineData("1 # 2", 3, "unexpected character '#' at column 3")]
    [InlineData("1 + * 2", 5, "unexpected '*' at column 5; expected a number, variable, function or '('")]
    [InlineData("sin(x,)", 7, "unexpected ')' at column 7")]
    [InlineData("sqrt + 1", 1, "function 'sqrt' at column 1 needs its arguments in parentheses")]
    [InlineData("x(2)", 1, "'x' at column 1 is not a function; write '*' to multiply")]
    [InlineData("1 + .", 5, "malformed number at column 5")]
    [InlineData("1e999", 1, "number '1e999' at column 1 is too large")]
    public void ReportsColumnAndFix(string formula, int column, string messageStart)
    {
        var error = Assert.Throws<ExpressionException>(() => CompiledIndexExpression.Compile(formula));
        Assert.Equal(column, error.Column);
        Assert.Equal(formula, error.Formula);
        Assert.StartsWith(messageStart, error.Message);
    }

    [Theory]
    [InlineData("Sqrt(x)", 1, "unknown function 'Sqrt' at column 1", "; names are case-sensitive, did you mean 'sqrt'?")]
    [InlineData("1 + X", 5, "unknown variable 'X' at column 5", "; names are case-sensitive, did you mean 'x'?")]
    public void SuggestsTheLowerCaseName(string formula, int column, string messageStart, string messageEnd)
    {
        var error = Assert.Throws<ExpressionException>(() => CompiledIndexExpression.Compile(formula));
        Assert.Equal(column, error.Column);
        Assert.StartsWith(messageStart, error.Message);
        Assert.EndsWith(messageEnd, error.Message);
    }

    [Fact]
    public void DeepNestingIsAnErrorNotAStackOverflow()
    {
        string formula = new string('(', 300) + "x" + new string(')', 300);
        var error = Assert.Throws<ExpressionException>(() => CompiledIndexExpression.Compile(formula));
        Assert.Contains("nests too deeply", error.Message);
        // Each '(' at column k starts nesting level k; level 201 is the first one past the limit of 200.
        Assert.Equal(201, error.Column);
    }

    [Fact]
    public void OverlongFormulaIsAnError()
    {
        // "x+x+…": 2001 x's and 2000 '+' make 4001 tokens, so the first refused token (number 4001) is the last x.
        string formula = "x" + string.Concat(System.Linq.Enumerable.Repeat("+x", 2000));
        var error = Assert.Throws<ExpressionException>(() => CompiledIndexExpression.Compile(formula));
        Assert.StartsWith("formula too long", error.Message);
        Assert.Equal(formula.Length, error.Column);
        // Exactly at the limit ("-x+x…": 1 + 1 + 2·1999 = 4000 tokens) still compiles, and deep chains do not overflow.
        string longest = "-x" + string.Concat(System.Linq.Enumerable.Repeat("+x", 1999));
        Assert.Equal(-2 + 1999 * 2.0, CompiledIndexExpression.Compile(longest).Evaluate(new(2, 0, 0), out _));
    }

    [Fact]
    public void TryValidateReportsInsteadOfThrowing()
    {
        Assert.True(ExpressionCompiler.TryValidate("t*x + y", ["t", "x", "y", "z"], out ExpressionException? none));
        Assert.Null(none);

        Assert.False(ExpressionCompiler.TryValidate("t*x + r", ["t", "x", "y", "z"], out ExpressionException? error));
        Assert.NotNull(error);
        Assert.Equal(7, error!.Column);
        Assert.StartsWith("unknown variable 'r' at column 7; available: t, x, y, z", error.Message);

        Assert.True(CompiledIndexExpression.TryValidate("sqrt(2 - r^2)", out _));
        Assert.False(CompiledIndexExpression.TryValidate("sqrt(2 - r^2", out _));
    }

    [Theory]
    [InlineData("2t")]
    [InlineData("sin")]
    [InlineData("pi")]
    [InlineData("")]
    public void RejectsUnusableVariableNames(string name) =>
        Assert.Throws<ArgumentException>(() => ExpressionCompiler.Compile("1", ["x", name]));

    [Fact]
    public void RejectsRepeatedVariableNames() =>
        Assert.Throws<ArgumentException>(() => ExpressionCompiler.Compile("x", ["x", "x"]));
}
