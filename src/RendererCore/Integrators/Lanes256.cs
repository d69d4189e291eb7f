using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// 4 lanes in one 256-bit register (<see cref="Vector256{T}"/> of double). The operators are the vector forms of the
/// scalar ones (the JIT never contracts a product and a sum into a fused multiply-add), so each lane holds what
/// <see cref="ScalarLanes"/> computes for it.
/// </summary>
public struct Lanes256 : IDoubleLanes<Lanes256>
{
    public Vector256<double> Value;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Lanes256(Vector256<double> value) { Value = value; }

    public static int Count => 4;

    /// <summary>Whether the hardware runs these lanes as one register (otherwise they are emulated, correct but slow).</summary>
    public static bool IsHardwareAccelerated => Vector256.IsHardwareAccelerated;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 Broadcast(double value) => new(Vector256.Create(value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 operator +(Lanes256 a, Lanes256 b) => new(a.Value + b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 operator -(Lanes256 a, Lanes256 b) => new(a.Value - b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 operator *(Lanes256 a, Lanes256 b) => new(a.Value * b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 operator /(Lanes256 a, Lanes256 b) => new(a.Value / b.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 operator -(Lanes256 a) => new(-a.Value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 Sqrt(Lanes256 a) => new(Vector256.Sqrt(a.Value));

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 Abs(Lanes256 a) => new(Vector256.Abs(a.Value));

    /// <summary>The hardware maximum, with NaN forced where either input is NaN (the hardware instruction returns its second operand there).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 MaxOrNaN(Lanes256 a, Lanes256 b)
    {
        Vector256<double> ordered = Vector256.Equals(a.Value, a.Value) & Vector256.Equals(b.Value, b.Value);
        return new(Vector256.ConditionalSelect(ordered, Vector256.Max(a.Value, b.Value), a.Value + b.Value));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 Clamp01(Lanes256 value)
    {
        Vector256<double> v = value.Value, zero = Vector256<double>.Zero, one = Vector256<double>.One;
        return new(Vector256.ConditionalSelect(Vector256.LessThan(v, zero), zero, Vector256.ConditionalSelect(Vector256.GreaterThan(v, one), one, v)));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static Lanes256 IfPositive(Lanes256 condition, Lanes256 ifPositive, Lanes256 otherwise) =>
        new(Vector256.ConditionalSelect(Vector256.GreaterThan(condition.Value, Vector256<double>.Zero), ifPositive.Value, otherwise.Value));

    public double this[int lane]
    {
        readonly get => Unsafe.Add(ref Unsafe.As<Vector256<double>, double>(ref Unsafe.AsRef(in Value)), lane);
        set => Unsafe.Add(ref Unsafe.As<Vector256<double>, double>(ref Value), lane) = value;
    }
}
