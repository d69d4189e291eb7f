using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;

namespace XPrimeRay.RendererCore.Tests.Fields.Expressions;

/// <summary>
/// Brute-force oracle: walks a formula tree node by node with plain Math calls (Math.Pow for every ^), sharing
/// nothing and compiling nothing, so it is independent of the simplifier's and the compiler's shortcuts.
/// </summary>
internal static class ReferenceEvaluator
{
    public static double Evaluate(ExprNode node, double[] vars) => node switch
    {
        NumberNode n => n.Value,
        VariableNode v => vars[v.Index],
        NegateNode n => -Evaluate(n.Operand, vars),
        BinaryNode b => Binary(b.Operator, Evaluate(b.Left, vars), Evaluate(b.Right, vars)),
        CallNode c => Call(c.Function, Evaluate(c.First, vars), c.Second is null ? double.NaN : Evaluate(c.Second, vars)),
        _ => throw new ArgumentException(node.GetType().Name),
    };

    /// <summary>Parses <paramref name="formula"/> over x, y, z, r and evaluates it at <paramref name="p"/>.</summary>
    public static double EvaluateIndex(string formula, Double3 p) =>
        Evaluate(ExpressionCompiler.Parse(formula, CompiledIndexExpression.Variables), IndexVariables(p));

    public static double[] IndexVariables(Double3 p) => [p.X, p.Y, p.Z, Math.Sqrt(p.X * p.X + p.Y * p.Y + p.Z * p.Z)];

    private static double Binary(BinaryOperator op, double a, double b) => op switch
    {
        BinaryOperator.Add => a + b,
        BinaryOperator.Subtract => a - b,
        BinaryOperator.Multiply => a * b,
        BinaryOperator.Divide => a / b,
        BinaryOperator.Power => Math.Pow(a, b),
        _ => throw new ArgumentException(op.ToString()),
    };

    private static double Call(FunctionKind f, double a, double b) => f switch
    {
        FunctionKind.Sqrt => Math.Sqrt(a),
        FunctionKind.Exp => Math.Exp(a),
        FunctionKind.Log => Math.Log(a),
        FunctionKind.Sin => Math.Sin(a),
        FunctionKind.Cos => Math.Cos(a),
        FunctionKind.Tan => Math.Tan(a),
        FunctionKind.Asin => Math.Asin(a),
        FunctionKind.Acos => Math.Acos(a),
        FunctionKind.Atan => Math.Atan(a),
        FunctionKind.Atan2 => Math.Atan2(a, b),
        FunctionKind.Sinh => Math.Sinh(a),
        FunctionKind.Cosh => Math.Cosh(a),
        FunctionKind.Tanh => Math.Tanh(a),
        FunctionKind.Abs => Math.Abs(a),
        FunctionKind.Min => Math.Min(a, b),
        FunctionKind.Max => Math.Max(a, b),
        FunctionKind.Sign => double.IsNaN(a) ? a : Math.Sign(a),
        FunctionKind.Step => double.IsNaN(a) ? a : a > 0 ? 1 : a < 0 ? 0 : 0.5,
        _ => throw new ArgumentException(f.ToString()),
    };
}
