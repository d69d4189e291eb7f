using System;
using System.Globalization;

namespace XPrimeRay.RendererCore.Fields.Expressions;

internal enum BinaryOperator : byte { Add, Subtract, Multiply, Divide, Power }

/// <summary>
/// Immutable formula tree node with structural equality (hash cached at construction), so equal subtrees
/// built separately — by the parser, the simplifier or the differentiator — are recognised as one for sharing.
/// </summary>
internal abstract class ExprNode : IEquatable<ExprNode>
{
    private readonly int _hash;

    protected ExprNode(int hash) { _hash = hash; }

    public sealed override int GetHashCode() => _hash;

    public sealed override bool Equals(object? obj) => obj is ExprNode other && Equals(other);

    public bool Equals(ExprNode? other) =>
        ReferenceEquals(this, other) || (other is not null && other._hash == _hash && SameShape(other));

    protected abstract bool SameShape(ExprNode other);

    /// <summary>True if this is the number <paramref name="value"/> (either zero matches 0).</summary>
    public bool IsNumber(double value) => this is NumberNode n && n.Value == value;
}

internal sealed class NumberNode : ExprNode
{
    public double Value { get; }

    // Bitwise identity keeps 0 and −0 apart so sharing never changes a result's sign.
    public NumberNode(double value) : base(HashCode.Combine(1, BitConverter.DoubleToInt64Bits(value))) { Value = value; }

    protected override bool SameShape(ExprNode other) =>
        other is NumberNode n && BitConverter.DoubleToInt64Bits(n.Value) == BitConverter.DoubleToInt64Bits(Value);

    public override string ToString() => Value.ToString("R", CultureInfo.InvariantCulture);
}

/// <summary>The variable at <see cref="Index"/> in the caller's variable list.</summary>
internal sealed class VariableNode : ExprNode
{
    public int Index { get; }
    public string Name { get; }

    public VariableNode(int index, string name) : base(HashCode.Combine(2, index)) { Index = index; Name = name; }

    protected override bool SameShape(ExprNode other) => other is VariableNode v && v.Index == Index;

    public override string ToString() => Name;
}

internal sealed class NegateNode : ExprNode
{
    public ExprNode Operand { get; }

    public NegateNode(ExprNode operand) : base(HashCode.Combine(3, operand)) { Operand = operand; }

    protected override bool SameShape(ExprNode other) => other is NegateNode n && n.Operand.Equals(Operand);

    public override string ToString() => $"(-{Operand})";
}

internal sealed class BinaryNode : ExprNode
{
    public BinaryOperator Operator { get; }
    public ExprNode Left { get; }
    public ExprNode Right { get; }

    public BinaryNode(BinaryOperator op, ExprNode left, ExprNode right) : base(HashCode.Combine(4, op, left, right))
    {
        Operator = op;
        Left = left;
        Right = right;
    }

    protected override bool SameShape(ExprNode other) =>
        other is BinaryNode b && b.Operator == Operator && b.Left.Equals(Left) && b.Right.Equals(Right);

    public override string ToString()
    {
        string symbol = Operator switch
        {
            BinaryOperator.Add => "+",
            BinaryOperator.Subtract => "-",
            BinaryOperator.Multiply => "*",
            BinaryOperator.Divide => "/",
            _ => "^",
        };
        return $"({Left} {symbol} {Right})";
    }
}

/// <summary>A built-in function call; <see cref="Second"/> is set exactly when the function takes two arguments.</summary>
internal sealed class CallNode : ExprNode
{
    public FunctionKind Function { get; }
    public ExprNode First { get; }
    public ExprNode? Second { get; }

    public CallNode(FunctionKind function, ExprNode first, ExprNode? second = null)
        : base(HashCode.Combine(5, function, first, second))
    {
        if ((second is null) != (Functions.Arity(function) == 1))
            throw new ArgumentException($"{Functions.Name(function)} takes {Functions.Arity(function)} argument(s)");
        Function = function;
        First = first;
        Second = second;
    }

    protected override bool SameShape(ExprNode other) =>
        other is CallNode c && c.Function == Function && c.First.Equals(First) && Equals(c.Second, Second);

    public override string ToString() =>
        Second is null ? $"{Functions.Name(Function)}({First})" : $"{Functions.Name(Function)}({First}, {Second})";
}
