using System;
using System.Collections.Generic;
using System.Linq.Expressions;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// A user formula for the refractive index n over local x, y, z and r = √(x²+y²+z²) (the Expression curve),
/// compiled once to a delegate returning n and its exact gradient. Immutable, thread-safe, allocation-free.
/// </summary>
public sealed class CompiledIndexExpression
{
    private delegate double Kernel(double x, double y, double z, out Double3 gradient);

    /// <summary>The names a formula may use, in this order.</summary>
    public static IReadOnlyList<string> Variables { get; } = Array.AsReadOnly(new[] { "x", "y", "z", "r" });

    private const int R = 3;

    private readonly Kernel _kernel;

    private CompiledIndexExpression(string source, Kernel kernel)
    {
        Source = source;
        _kernel = kernel;
    }

    /// <summary>The formula as written.</summary>
    public string Source { get; }

    /// <summary>Compiles <paramref name="source"/>, e.g. "(1 + 0.5/r)^3 / (1 - 0.5/r)" or "sqrt(2 - r^2)".</summary>
    /// <exception cref="ExpressionException">The formula does not parse; the message says where and why.</exception>
    public static CompiledIndexExpression Compile(string source)
    {
        ExprNode value = Simplifier.Simplify(ExpressionCompiler.Parse(source, Variables));
        var roots = new ExprNode[5];
        roots[0] = value;
        for (int i = 0; i < 4; i++) roots[i + 1] = Differentiator.Differentiate(value, i);
        return new CompiledIndexExpression(source, BuildKernel(roots));
    }

    /// <summary>Checks that <paramref name="source"/> parses, for scene validation; see <see cref="ExpressionCompiler.TryValidate"/>.</summary>
    public static bool TryValidate(string source, out ExpressionException? error) =>
        ExpressionCompiler.TryValidate(source, Variables, out error);

    /// <summary>
    /// n at the local point; <paramref name="gradient"/> receives ∇n with respect to x, y, z, r's share entering
    /// through ∂r/∂x = x/r. At r = 0 that share is defined as 0, so formulas in r do not turn NaN at the origin.
    /// </summary>
    public double Evaluate(Double3 local, out Double3 gradient) => _kernel(local.X, local.Y, local.Z, out gradient);

    public override string ToString() => Source;

    private static Kernel BuildKernel(ExprNode[] roots)
    {
        ParameterExpression[] xyz =
        [
            Expression.Parameter(typeof(double), "x"),
            Expression.Parameter(typeof(double), "y"),
            Expression.Parameter(typeof(double), "z"),
        ];
        ParameterExpression gradient = Expression.Parameter(typeof(Double3).MakeByRefType(), "gradient");
        ParameterExpression r = Expression.Variable(typeof(double), "r");
        var body = new List<Expression>();
        var locals = new List<ParameterExpression>();
        bool usesR = false;
        Expression Variable(VariableNode v)
        {
            if (v.Index != R) return xyz[v.Index];
            if (!usesR)
            {
                usesR = true;
                locals.Add(r);
                Expression squares = Expression.Add(Expression.Add(
                    Expression.Multiply(xyz[0], xyz[0]), Expression.Multiply(xyz[1], xyz[1])), Expression.Multiply(xyz[2], xyz[2]));
                body.Add(Expression.Assign(r, Expression.Call(typeof(Math).GetMethod(nameof(Math.Sqrt))!, squares)));
            }
            return r;
        }

        var emitter = new DagEmitter(Variable);
        Expression[] results = emitter.Emit(roots);
        body.AddRange(emitter.Statements);
        locals.AddRange(emitter.Locals);
        ParameterExpression value = Expression.Variable(typeof(double), "value");
        locals.Add(value);
        body.Add(Expression.Assign(value, results[0]));

        var components = new Expression[3];
        if (roots[1 + R].IsNumber(0))
        {
            for (int i = 0; i < 3; i++) components[i] = results[1 + i];
        }
        else
        {
            // ∂n/∂r · x_i / r; the ratio (∂n/∂r)/r is formed once and is 0 at the origin by definition.
            ParameterExpression perR = Expression.Variable(typeof(double), "dndrOverR");
            locals.Add(perR);
            body.Add(Expression.Assign(perR, Expression.Condition(
                Expression.GreaterThan(r, Expression.Constant(0.0)),
                Expression.Divide(results[1 + R], r),
                Expression.Constant(0.0))));
            for (int i = 0; i < 3; i++)
            {
                Expression viaR = Expression.Multiply(perR, xyz[i]);
                components[i] = roots[1 + i].IsNumber(0) ? viaR : Expression.Add(results[1 + i], viaR);
            }
        }
        body.Add(Expression.Assign(gradient, Expression.New(
            typeof(Double3).GetConstructor([typeof(double), typeof(double), typeof(double)])!, components)));
        body.Add(value);
        return Expression.Lambda<Kernel>(Expression.Block(locals, body), [.. xyz, gradient]).Compile();
    }
}
