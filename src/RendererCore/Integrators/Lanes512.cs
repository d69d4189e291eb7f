using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// 8 lanes in one 512-bit register (<see cref="Vector512{T}"/> of double). The operators are the vector forms of the
/// scalar ones (the JIT never contracts a product and a sum into a fused multiply-add), so each lane holds what
/// <see cref="ScalarLanes"/> computes for it.
/// </summary>
public struct Lanes512 : IDoubleLanes<Lanes512>
{
    public Vector512<double> Value;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Lanes512(Vector512<double> value) { Value = value; }

    public static int Count => 8;

    /// <summary>Whether the hardware runs these lanes as one register (otherwise they are emulated, correct but slow).</summary>
    public static bool IsHardwareAccelerated => Vector512.IsHardwareAccelerated;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 Broadcast(double value) => new(Vector512.Create(value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 operator +(Lanes512 a, Lanes512 b) => new(a.Value + b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 operator -(Lanes512 a, Lanes512 b) => new(a.Value - b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 operator *(Lanes512 a, Lanes512 b) => new(a.Value * b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 operator /(Lanes512 a, Lanes512 b) => new(a.Value / b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 operator -(Lanes512 a) => new(-a.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 Sqrt(Lanes512 a) => new(Vector512.Sqrt(a.Value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 Abs(Lanes512 a) => new(Vector512.Abs(a.Value));

    /// <summary>The hardware maximum, with NaN forced where either input is NaN (the hardware instruction returns its second operand there).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 MaxOrNaN(Lanes512 a, Lanes512 b)
    {
        Vector512<double> ordered = Vector512.Equals(a.Value, a.Value) & Vector512.Equals(b.Value, b.Value);
        return new(Vector512.ConditionalSelect(ordered, Vector512.Max(a.Value, b.Value), a.Value + b.Value));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 Clamp01(Lanes512 value)
    {
        Vector512<double> v = value.Value, zero = Vector512<double>.Zero, one = Vector512<double>.One;
        return new(Vector512.ConditionalSelect(Vector512.LessThan(v, zero), zero, Vector512.ConditionalSelect(Vector512.GreaterThan(v, one), one, v)));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes512 IfPositive(Lanes512 condition, Lanes512 ifPositive, Lanes512 otherwise) =>
        new(Vector512.ConditionalSelect(Vector512.GreaterThan(condition.Value, Vector512<double>.Zero), ifPositive.Value, otherwise.Value));

    public double this[int lane]
    {
        readonly get => Unsafe.Add(ref Unsafe.As<Vector512<double>, double>(ref Unsafe.AsRef(in Value)), lane);
        set => Unsafe.Add(ref Unsafe.As<Vector512<double>, double>(ref Value), lane) = value;
    }
}
