using System;

namespace XPrimeRay.RendererCore.Fields.Expressions;

/// <summary>
/// Node constructors that fold constants and drop identities (x+0, x*1, x*0, 0/x, x/1, x^1, x^0, −−x). No rewrite
/// reassociates, so a simplified tree evaluates to the raw tree's value (up to the sign of zero) wherever the raw
/// tree is finite and free of 0/0. x*0 → 0 deliberately forgets that ∞*0 is NaN: derivative terms of variables
/// that do not occur must vanish.
/// </summary>
internal static class Simplifier
{
    private static readonly NumberNode Zero = new(0), One = new(1);

    /// <summary>Rebuilds <paramref name="node"/> bottom-up through the simplifying constructors.</summary>
    public static ExprNode Simplify(ExprNode node) => node switch
    {
        NegateNode n => Negate(Simplify(n.Operand)),
        BinaryNode b => Binary(b.Operator, Simplify(b.Left), Simplify(b.Right)),
        CallNode c => Call(c.Function, Simplify(c.First), c.Second is null ? null : Simplify(c.Second)),
        _ => node,
    };

    public static ExprNode Number(double value) => new NumberNode(value);

    public static ExprNode Binary(BinaryOperator op, ExprNode a, ExprNode b) => op switch
    {
        BinaryOperator.Add => Add(a, b),
        BinaryOperator.Subtract => Subtract(a, b),
        BinaryOperator.Multiply => Multiply(a, b),
        BinaryOperator.Divide => Divide(a, b),
        _ => Power(a, b),
    };

    public static ExprNode Negate(ExprNode a) => a switch
    {
        NumberNode n => new NumberNode(-n.Value),
        NegateNode n => n.Operand,
        _ => new NegateNode(a),
    };

    public static ExprNode Add(ExprNode a, ExprNode b)
    {
        if (a is NumberNode x && b is NumberNode y) return new NumberNode(x.Value + y.Value);
        if (a.IsNumber(0)) return b;
        if (b.IsNumber(0)) return a;
        if (b is NegateNode nb) return Subtract(a, nb.Operand);
        if (a is NegateNode na) return Subtract(b, na.Operand);
        return new BinaryNode(BinaryOperator.Add, a, b);
    }

    public static ExprNode Subtract(ExprNode a, ExprNode b)
    {
        if (a is NumberNode x && b is NumberNode y) return new NumberNode(x.Value - y.Value);
        if (b.IsNumber(0)) return a;
        if (a.IsNumber(0)) return Negate(b);
        if (b is NegateNode nb) return Add(a, nb.Operand);
        return new BinaryNode(BinaryOperator.Subtract, a, b);
    }

    public static ExprNode Multiply(ExprNode a, ExprNode b)
    {
        if (a is NumberNode x && b is NumberNode y) return new NumberNode(x.Value * y.Value);
        if (a.IsNumber(0) || b.IsNumber(0)) return Zero;
        if (a.IsNumber(1)) return b;
        if (b.IsNumber(1)) return a;
        if (a.IsNumber(-1)) return Negate(b);
        if (b.IsNumber(-1)) return Negate(a);
        // Negation is exact, so pulling it outward lets −a*−b cancel and a + (−p)*q become a − p*q.
        if (a is NegateNode na) return Negate(Multiply(na.Operand, b));
        if (b is NegateNode nb) return Negate(Multiply(a, nb.Operand));
        // Multiplication commutes exactly; a canonical constant-first order lets 2*x and x*2 be shared.
        if (b is NumberNode) return new BinaryNode(BinaryOperator.Multiply, b, a);
        return new BinaryNode(BinaryOperator.Multiply, a, b);
    }

    public static ExprNode Divide(ExprNode a, ExprNode b)
    {
        if (a is NumberNode x && b is NumberNode y) return new NumberNode(x.Value / y.Value);
        if (a.IsNumber(0)) return Zero;
        if (b.IsNumber(1)) return a;
        if (b.IsNumber(-1)) return Negate(a);
        if (a is NegateNode na) return Negate(Divide(na.Operand, b));
        if (b is NegateNode nb) return Negate(Divide(a, nb.Operand));
        return new BinaryNode(BinaryOperator.Divide, a, b);
    }

    public static ExprNode Power(ExprNode a, ExprNode b)
    {
        if (a is NumberNode x && b is NumberNode y) return new NumberNode(Math.Pow(x.Value, y.Value));
        if (b.IsNumber(0) || a.IsNumber(1)) return One;
        if (b.IsNumber(1)) return a;
        return new BinaryNode(BinaryOperator.Power, a, b);
    }

    public static ExprNode Call(FunctionKind function, ExprNode a, ExprNode? b = null)
    {
        if (a is NumberNode x && (b is null || b is NumberNode))
            return new NumberNode(Functions.Apply(function, x.Value, b is NumberNode y ? y.Value : 0));
        return new CallNode(function, a, b);
    }
}
