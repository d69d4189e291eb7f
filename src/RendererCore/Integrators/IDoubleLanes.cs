namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Several doubles processed together, one per lane (one ray per lane in lane-parallel integrators), with the IEEE
/// operations of scalar <see cref="double"/> arithmetic applied lane by lane: no fused multiply-add, so a computation
/// written once over <typeparamref name="TSelf"/> gives every lane the bits the scalar code gives (<see cref="ScalarLanes"/>
/// is that scalar code). Used through generic parameters (<c>where T : struct, IDoubleLanes&lt;T&gt;</c>): every operator is
/// a static call the JIT inlines into one vector instruction.
/// </summary>
public interface IDoubleLanes<TSelf> where TSelf : struct, IDoubleLanes<TSelf>
{
    /// <summary>How many lanes.</summary>
    static abstract int Count { get; }

    /// <summary>Every lane <paramref name="value"/>.</summary>
    static abstract TSelf Broadcast(double value);

    static abstract TSelf operator +(TSelf a, TSelf b);
    static abstract TSelf operator -(TSelf a, TSelf b);
    static abstract TSelf operator *(TSelf a, TSelf b);
    static abstract TSelf operator /(TSelf a, TSelf b);
    static abstract TSelf operator -(TSelf a);

    /// <summary>√ per lane (correctly rounded, as <see cref="System.Math.Sqrt"/>).</summary>
    static abstract TSelf Sqrt(TSelf a);

    /// <summary>|a| per lane (as <see cref="System.Math.Abs(double)"/>).</summary>
    static abstract TSelf Abs(TSelf a);

    /// <summary><see cref="System.Math.Max(double, double)"/> per lane for non-negative or NaN inputs: NaN when either is NaN.</summary>
    static abstract TSelf MaxOrNaN(TSelf a, TSelf b);

    /// <summary>Per lane <c>value &lt; 0 ? 0 : value &gt; 1 ? 1 : value</c> (NaN stays NaN), as <c>ScalarMath.Clamp(value, 0, 1)</c>.</summary>
    static abstract TSelf Clamp01(TSelf value);

    /// <summary>Per lane <c>condition &gt; 0 ? ifPositive : otherwise</c>.</summary>
    static abstract TSelf IfPositive(TSelf condition, TSelf ifPositive, TSelf otherwise);

    /// <summary>Lane <paramref name="lane"/>'s value.</summary>
    double this[int lane] { get; set; }
}
