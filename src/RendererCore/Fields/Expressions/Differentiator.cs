using System;
using System.Collections.Generic;
using S = XPrimeRay.RendererCore.Fields.Expressions.Simplifier;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// Symbolic partial derivative of a formula tree. Results are built through <see cref="Simplifier"/> and reuse
/// the original subtrees (e.g. d sqrt(u) = u' / (2·sqrt(u)) refers to the same sqrt node), so the compiler can
/// compute shared pieces once for the value and every partial.
/// </summary>
internal sealed class Differentiator
{
    private readonly int _variable;
    private readonly Dictionary<ExprNode, ExprNode> _memo = new();

    private Differentiator(int variable) { _variable = variable; }

    /// <summary>∂<paramref name="node"/>/∂(variable number <paramref name="variable"/>), simplified.</summary>
    public static ExprNode Differentiate(ExprNode node, int variable) => new Differentiator(variable).D(node);

    private ExprNode D(ExprNode node)
    {
        if (_memo.TryGetValue(node, out ExprNode? known)) return known;
        ExprNode result = node switch
        {
            NumberNode => S.Number(0),
            VariableNode v => S.Number(v.Index == _variable ? 1 : 0),
            NegateNode n => S.Negate(D(n.Operand)),
            BinaryNode b => Binary(b),
            CallNode c => Call(c),
            _ => throw new InvalidOperationException($"unknown node {node.GetType().Name}"),
        };
        _memo[node] = result;
        return result;
    }

    private ExprNode Binary(BinaryNode node)
    {
        ExprNode a = node.Left, b = node.Right;
        ExprNode da = D(a), db = D(b);
        switch (node.Operator)
        {
            case BinaryOperator.Add: return S.Add(da, db);
            case BinaryOperator.Subtract: return S.Subtract(da, db);
            case BinaryOperator.Multiply: return S.Add(S.Multiply(da, b), S.Multiply(a, db));
            // (a/b)' = (a' − (a/b)·b') / b reuses the quotient itself instead of squaring b.
            case BinaryOperator.Divide: return S.Divide(S.Subtract(da, S.Multiply(node, db)), b);
            default: return Power(node, a, b, da, db);
        }
    }

    private static ExprNode Power(ExprNode node, ExprNode a, ExprNode b, ExprNode da, ExprNode db)
    {
        // Exponent independent of the variable: b·a^(b−1)·a', which stays finite at a = 0 (the general
        // form a^b·(b'·ln a + b·a'/a) would not). A constant b folds b−1, keeping the integer-power fast path.
        if (db.IsNumber(0))
            return S.Multiply(S.Multiply(b, S.Power(a, S.Subtract(b, S.Number(1)))), da);
        ExprNode logA = S.Call(FunctionKind.Log, a);
        if (da.IsNumber(0))
            return S.Multiply(S.Multiply(node, logA), db);
        return S.Multiply(node, S.Add(S.Multiply(db, logA), S.Divide(S.Multiply(b, da), a)));
    }

    private ExprNode Call(CallNode node)
    {
        ExprNode a = node.First;
        ExprNode da = D(a);
        if (node.Second is ExprNode b)
            return TwoArguments(node.Function, a, b, da, D(b));
        if (da.IsNumber(0)) return da;

        ExprNode one = S.Number(1);
        return node.Function switch
        {
            FunctionKind.Sqrt => S.Divide(da, S.Multiply(S.Number(2), node)),
            FunctionKind.Exp => S.Multiply(node, da),
            FunctionKind.Log => S.Divide(da, a),
            FunctionKind.Sin => S.Multiply(S.Call(FunctionKind.Cos, a), da),
            FunctionKind.Cos => S.Negate(S.Multiply(S.Call(FunctionKind.Sin, a), da)),
            FunctionKind.Tan => S.Multiply(S.Add(one, S.Multiply(node, node)), da),
            FunctionKind.Asin => S.Divide(da, S.Call(FunctionKind.Sqrt, S.Subtract(one, S.Multiply(a, a)))),
            FunctionKind.Acos => S.Negate(S.Divide(da, S.Call(FunctionKind.Sqrt, S.Subtract(one, S.Multiply(a, a))))),
            FunctionKind.Atan => S.Divide(da, S.Add(one, S.Multiply(a, a))),
            FunctionKind.Sinh => S.Multiply(S.Call(FunctionKind.Cosh, a), da),
            FunctionKind.Cosh => S.Multiply(S.Call(FunctionKind.Sinh, a), da),
            FunctionKind.Tanh => S.Multiply(S.Subtract(one, S.Multiply(node, node)), da),
            FunctionKind.Abs => S.Multiply(S.Call(FunctionKind.Sign, a), da),
            FunctionKind.Sign or FunctionKind.Step => S.Number(0),
            _ => throw new InvalidOperationException($"no derivative rule for {node.Function}"),
        };
    }

    private static ExprNode TwoArguments(FunctionKind function, ExprNode a, ExprNode b, ExprNode da, ExprNode db)
    {
        switch (function)
        {
            case FunctionKind.Atan2:
                // atan2(a, b) = angle of the point (b, a): d = (b·a' − a·b') / (a² + b²).
                return S.Divide(S.Subtract(S.Multiply(b, da), S.Multiply(a, db)),
                                S.Add(S.Multiply(a, a), S.Multiply(b, b)));
            case FunctionKind.Min:
            case FunctionKind.Max:
                // Pick the active branch with exact 0/1 weights (½ each at a tie) rather than (a'+b' ∓ sign·(a'−b'))/2,
                // which cancels catastrophically when the two slopes differ in magnitude.
                ExprNode aWins = function == FunctionKind.Min ? S.Subtract(b, a) : S.Subtract(a, b);
                ExprNode bWins = function == FunctionKind.Min ? S.Subtract(a, b) : S.Subtract(b, a);
                return S.Add(S.Multiply(S.Call(FunctionKind.Step, aWins), da),
                             S.Multiply(S.Call(FunctionKind.Step, bWins), db));
            default:
                throw new InvalidOperationException($"no derivative rule for {function}");
        }
    }
}
