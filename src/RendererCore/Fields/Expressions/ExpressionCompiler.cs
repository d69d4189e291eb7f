using System;
using System.Collections.Generic;
using System.Linq.Expressions;
using System.Reflection;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// Compiles a user formula over a caller-chosen list of variables into a delegate that returns the value and
/// every exact partial derivative in one pass. Formulas may use numbers (1.5, 1e-3), the variables, the constants
/// pi and e, + - * / ^ (right-associative; -x^2 = -(x^2)), parentheses and the functions sqrt exp log sin cos
/// tan asin acos atan atan2(y,x) sinh cosh tanh abs min max pow(a,b).
/// </summary>
public static class ExpressionCompiler
{
    /// <summary>Compiles <paramref name="source"/>; partial i is with respect to <paramref name="variables"/>[i].</summary>
    /// <exception cref="ExpressionException">The formula does not parse; the message says where and why.</exception>
    /// <exception cref="ArgumentException">A variable name is not an identifier, repeats, or names a function or constant.</exception>
    public static CompiledFunction Compile(string source, IReadOnlyList<string> variables)
    {
        string[] names = CheckVariables(variables);
        ExprNode value = Simplifier.Simplify(Parser.Parse(source, names));
        var roots = new ExprNode[names.Length + 1];
        roots[0] = value;
        for (int i = 0; i < names.Length; i++) roots[i + 1] = Differentiator.Differentiate(value, i);
        return new CompiledFunction(source, names, BuildKernel(roots, names.Length));
    }

    /// <summary>
    /// Checks that <paramref name="source"/> parses over <paramref name="variables"/> without compiling it,
    /// for scene-file validation. <paramref name="error"/> is null exactly when this returns true.
    /// </summary>
    public static bool TryValidate(string source, IReadOnlyList<string> variables, out ExpressionException? error)
    {
        string[] names = CheckVariables(variables);
        try
        {
            Parser.Parse(source, names);
            error = null;
            return true;
        }
        catch (ExpressionException e)
        {
            error = e;
            return false;
        }
    }

    /// <summary>Parses to the raw (unsimplified) tree; for tests and reference evaluation.</summary>
    internal static ExprNode Parse(string source, IReadOnlyList<string> variables) =>
        Parser.Parse(source, CheckVariables(variables));

    private static string[] CheckVariables(IReadOnlyList<string> variables)
    {
        ArgumentNullException.ThrowIfNull(variables);
        string[] names = new string[variables.Count];
        var seen = new HashSet<string>(StringComparer.Ordinal);
        for (int i = 0; i < names.Length; i++)
        {
            string name = variables[i];
            if (!IsIdentifier(name))
                throw new ArgumentException($"variable name '{name}' must be letters, digits and '_', not starting with a digit", nameof(variables));
            if (Functions.IsUserName(name) || name is "pi" or "e")
                throw new ArgumentException($"variable name '{name}' is taken by a built-in function or constant", nameof(variables));
            if (!seen.Add(name))
                throw new ArgumentException($"variable name '{name}' appears twice", nameof(variables));
            names[i] = name;
        }
        return names;
    }

    private static bool IsIdentifier(string? name)
    {
        if (string.IsNullOrEmpty(name) || char.IsAsciiDigit(name[0])) return false;
        foreach (char c in name)
            if (!char.IsAsciiLetterOrDigit(c) && c != '_') return false;
        return true;
    }

    private static readonly MethodInfo LoadMethod = typeof(KernelMemory).GetMethod(nameof(KernelMemory.Load))!;
    private static readonly MethodInfo StoreMethod = typeof(KernelMemory).GetMethod(nameof(KernelMemory.Store))!;

    /// <summary>roots[0] is the value, roots[1 + i] the partial for variable i.</summary>
    private static CompiledFunction.Kernel BuildKernel(ExprNode[] roots, int count)
    {
        ParameterExpression input = Expression.Parameter(typeof(nint), "variables");
        ParameterExpression output = Expression.Parameter(typeof(nint), "partials");
        var loaded = new ParameterExpression?[count];
        var loads = new List<Expression>();
        Expression Variable(VariableNode v)
        {
            if (loaded[v.Index] is null)
            {
                loaded[v.Index] = Expression.Variable(typeof(double), v.Name);
                loads.Add(Expression.Assign(loaded[v.Index]!, Expression.Call(LoadMethod, input, Expression.Constant(v.Index))));
            }
            return loaded[v.Index]!;
        }

        var emitter = new DagEmitter(Variable);
        Expression[] results = emitter.Emit(roots);
        var body = new List<Expression>(loads);
        body.AddRange(emitter.Statements);
        ParameterExpression value = Expression.Variable(typeof(double), "value");
        body.Add(Expression.Assign(value, results[0]));
        for (int i = 0; i < count; i++)
            body.Add(Expression.Call(StoreMethod, output, Expression.Constant(i), results[i + 1]));
        body.Add(value);

        var locals = new List<ParameterExpression>(emitter.Locals) { value };
        foreach (ParameterExpression? p in loaded) if (p is not null) locals.Add(p);
        return Expression.Lambda<CompiledFunction.Kernel>(Expression.Block(locals, body), input, output).Compile();
    }
}

/// <summary>Raw reads and writes for compiled kernels, which cannot take spans or pointers directly.</summary>
internal static unsafe class KernelMemory
{
    public static double Load(nint block, int index) => ((double*)block)[index];

    public static void Store(nint block, int index, double value) => ((double*)block)[index] = value;
}
