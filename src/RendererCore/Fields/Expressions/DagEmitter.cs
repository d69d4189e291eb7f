using System;
using System.Collections.Generic;
using System.Linq.Expressions;
using System.Reflection;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// Turns several formula trees (a value and its partials) into one straight-line System.Linq.Expressions
/// block. Structurally equal subtrees are computed once into a local whenever they are used more than once
/// across all the trees; single-use subtrees stay inline.
/// </summary>
internal sealed class DagEmitter
{
    /// <summary>Integer exponents up to this size become multiplications (≤ ~|n| ulp from Math.Pow, much faster).</summary>
    private const int MaxMultipliedPower = 16;

    private static readonly MethodInfo PowMethod = typeof(Math).GetMethod(nameof(Math.Pow), [typeof(double), typeof(double)])!;

    private readonly Func<VariableNode, Expression> _variable;
    private readonly Dictionary<ExprNode, int> _uses = new();
    private readonly Dictionary<ExprNode, Expression> _emitted = new();

    /// <summary>Locals the emitted statements assign; declare them in the enclosing block.</summary>
    public List<ParameterExpression> Locals { get; } = new();

    /// <summary>Assignments of shared subexpressions, in dependency order.</summary>
    public List<Expression> Statements { get; } = new();

    /// <param name="variable">How to read a variable (a parameter or a local the caller has already assigned).</param>
    public DagEmitter(Func<VariableNode, Expression> variable) { _variable = variable; }

    /// <summary>
    /// Expressions for <paramref name="roots"/>, valid after <see cref="Statements"/> have run. Call once with
    /// every tree, so that sharing between them is seen.
    /// </summary>
    public Expression[] Emit(IReadOnlyList<ExprNode> roots)
    {
        foreach (ExprNode root in roots) CountUses(root);
        var results = new Expression[roots.Count];
        for (int i = 0; i < roots.Count; i++) results[i] = EmitNode(roots[i]);
        return results;
    }

    private void CountUses(ExprNode node)
    {
        if (_uses.TryGetValue(node, out int count)) { _uses[node] = count + 1; return; }
        _uses[node] = 1;
        foreach (ExprNode child in Children(node)) CountUses(child);
    }

    private static IEnumerable<ExprNode> Children(ExprNode node)
    {
        switch (node)
        {
            case NegateNode n: yield return n.Operand; break;
            case BinaryNode b: yield return b.Left; yield return b.Right; break;
            case CallNode c:
                yield return c.First;
                if (c.Second is not null) yield return c.Second;
                break;
        }
    }

    private Expression EmitNode(ExprNode node)
    {
        if (node is NumberNode number) return Expression.Constant(number.Value);
        if (node is VariableNode variable) return _variable(variable);
        if (_emitted.TryGetValue(node, out Expression? known)) return known;

        Expression built = node switch
        {
            NegateNode n => Expression.Negate(EmitNode(n.Operand)),
            BinaryNode b => EmitBinary(b),
            CallNode c => EmitCall(c),
            _ => throw new InvalidOperationException($"unknown node {node.GetType().Name}"),
        };
        if (_uses[node] > 1) built = Share(built);
        _emitted[node] = built;
        return built;
    }

    private Expression Share(Expression value)
    {
        ParameterExpression local = Expression.Variable(typeof(double));
        Locals.Add(local);
        Statements.Add(Expression.Assign(local, value));
        return local;
    }

    private Expression EmitBinary(BinaryNode node)
    {
        if (node.Operator == BinaryOperator.Power && node.Right is NumberNode exponent && IsSmallInteger(exponent.Value))
            return IntegerPower(EmitNode(node.Left), (int)exponent.Value);

        Expression left = EmitNode(node.Left), right = EmitNode(node.Right);
        return node.Operator switch
        {
            BinaryOperator.Add => Expression.Add(left, right),
            BinaryOperator.Subtract => Expression.Subtract(left, right),
            BinaryOperator.Multiply => Expression.Multiply(left, right),
            BinaryOperator.Divide => Expression.Divide(left, right),
            _ => Expression.Call(PowMethod, left, right),
        };
    }

    private static bool IsSmallInteger(double v) => v == Math.Floor(v) && Math.Abs(v) <= MaxMultipliedPower && v != 0;

    /// <summary>a^n by binary powering (n = 3 → t·t·t as (t·t)·t); a negative n takes the reciprocal at the end.</summary>
    private Expression IntegerPower(Expression basis, int n)
    {
        if (basis is not (ParameterExpression or ConstantExpression)) basis = Share(basis);
        int m = Math.Abs(n);
        Expression? result = null;
        Expression square = basis;
        while (true)
        {
            if ((m & 1) != 0) result = result is null ? square : Expression.Multiply(result, square);
            m >>= 1;
            if (m == 0) break;
            // A square is reused only if a higher one is still to be built from it.
            Expression next = Expression.Multiply(square, square);
            square = m > 1 ? Share(next) : next;
        }
        Expression power = result!; // |n| ≥ 1 has a set bit, so the loop assigned it
        return n > 0 ? power : Expression.Divide(Expression.Constant(1.0), power);
    }

    private Expression EmitCall(CallNode node)
    {
        MethodInfo method = MethodFor(node.Function);
        return node.Second is null
            ? Expression.Call(method, EmitNode(node.First))
            : Expression.Call(method, EmitNode(node.First), EmitNode(node.Second));
    }

    private static MethodInfo MethodFor(FunctionKind function)
    {
        if (function is FunctionKind.Sign or FunctionKind.Step)
            return typeof(Functions).GetMethod(function.ToString(), BindingFlags.Public | BindingFlags.Static)!;
        Type[] args = Functions.Arity(function) == 2 ? [typeof(double), typeof(double)] : [typeof(double)];
        return typeof(Math).GetMethod(function.ToString(), args)!;
    }
}
