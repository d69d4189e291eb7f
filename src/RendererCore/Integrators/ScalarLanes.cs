using System;
using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>One lane: plain <see cref="double"/> arithmetic, the reference the vector lanes reproduce bit for bit.</summary>
public struct ScalarLanes : IDoubleLanes<ScalarLanes>
{
    public double Value;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public ScalarLanes(double value) { Value = value; }

    public static int Count => 1;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes Broadcast(double value) => new(value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes operator +(ScalarLanes a, ScalarLanes b) => new(a.Value + b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes operator -(ScalarLanes a, ScalarLanes b) => new(a.Value - b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes operator *(ScalarLanes a, ScalarLanes b) => new(a.Value * b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes operator /(ScalarLanes a, ScalarLanes b) => new(a.Value / b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes operator -(ScalarLanes a) => new(-a.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes Sqrt(ScalarLanes a) => new(Math.Sqrt(a.Value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes Abs(ScalarLanes a) => new(Math.Abs(a.Value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes MaxOrNaN(ScalarLanes a, ScalarLanes b) => new(Math.Max(a.Value, b.Value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes Clamp01(ScalarLanes value) => new(value.Value < 0 ? 0 : value.Value > 1 ? 1 : value.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static ScalarLanes IfPositive(ScalarLanes condition, ScalarLanes ifPositive, ScalarLanes otherwise) =>
        condition.Value > 0 ? ifPositive : otherwise;

    public double this[int lane]
    {
        readonly get => Value;
        set => Value = value;
    }
}
