using System;
using System.Runtime.CompilerServices;
using System.Runtime.Intrinsics;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Per-lane comparisons and selection for <see cref="IDoubleLanes{TSelf}"/> code with branches: a mask holds all bits set
/// in the lanes where the comparison holds (as the vector compare instructions give), zero elsewhere. The type tests fold
/// away in each specialisation, so every call is one vector instruction. Comparisons are IEEE's (false with a NaN).
/// </summary>
public static class LaneMasks
{
    /// <summary>All bits set where <c>a &lt;= b</c>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T LessOrEqual<T>(T a, T b) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512)) return As<Lanes512, T>(new Lanes512(Vector512.LessThanOrEqual(As<T, Lanes512>(a).Value, As<T, Lanes512>(b).Value)));
        if (typeof(T) == typeof(Lanes256)) return As<Lanes256, T>(new Lanes256(Vector256.LessThanOrEqual(As<T, Lanes256>(a).Value, As<T, Lanes256>(b).Value)));
        return Scalar<T>(a[0] <= b[0]);
    }

    /// <summary>All bits set where <c>a &lt; b</c>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T LessThan<T>(T a, T b) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512)) return As<Lanes512, T>(new Lanes512(Vector512.LessThan(As<T, Lanes512>(a).Value, As<T, Lanes512>(b).Value)));
        if (typeof(T) == typeof(Lanes256)) return As<Lanes256, T>(new Lanes256(Vector256.LessThan(As<T, Lanes256>(a).Value, As<T, Lanes256>(b).Value)));
        return Scalar<T>(a[0] < b[0]);
    }

    /// <summary>All bits set where <c>a == b</c>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T Equal<T>(T a, T b) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512)) return As<Lanes512, T>(new Lanes512(Vector512.Equals(As<T, Lanes512>(a).Value, As<T, Lanes512>(b).Value)));
        if (typeof(T) == typeof(Lanes256)) return As<Lanes256, T>(new Lanes256(Vector256.Equals(As<T, Lanes256>(a).Value, As<T, Lanes256>(b).Value)));
        return Scalar<T>(a[0] == b[0]);
    }

    /// <summary>Where both masks are set.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T And<T>(T a, T b) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512)) return As<Lanes512, T>(new Lanes512(As<T, Lanes512>(a).Value & As<T, Lanes512>(b).Value));
        if (typeof(T) == typeof(Lanes256)) return As<Lanes256, T>(new Lanes256(As<T, Lanes256>(a).Value & As<T, Lanes256>(b).Value));
        return Bits<T>(BitConverter.DoubleToInt64Bits(a[0]) & BitConverter.DoubleToInt64Bits(b[0]));
    }

    /// <summary>Where either mask is set.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T Or<T>(T a, T b) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512)) return As<Lanes512, T>(new Lanes512(As<T, Lanes512>(a).Value | As<T, Lanes512>(b).Value));
        if (typeof(T) == typeof(Lanes256)) return As<Lanes256, T>(new Lanes256(As<T, Lanes256>(a).Value | As<T, Lanes256>(b).Value));
        return Bits<T>(BitConverter.DoubleToInt64Bits(a[0]) | BitConverter.DoubleToInt64Bits(b[0]));
    }

    /// <summary>Where the mask is clear.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T Not<T>(T a) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512)) return As<Lanes512, T>(new Lanes512(~As<T, Lanes512>(a).Value));
        if (typeof(T) == typeof(Lanes256)) return As<Lanes256, T>(new Lanes256(~As<T, Lanes256>(a).Value));
        return Bits<T>(~BitConverter.DoubleToInt64Bits(a[0]));
    }

    /// <summary>Per lane <c>mask ? ifSet : otherwise</c>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static T Select<T>(T mask, T ifSet, T otherwise) where T : struct, IDoubleLanes<T>
    {
        if (typeof(T) == typeof(Lanes512))
            return As<Lanes512, T>(new Lanes512(Vector512.ConditionalSelect(As<T, Lanes512>(mask).Value, As<T, Lanes512>(ifSet).Value, As<T, Lanes512>(otherwise).Value)));
        if (typeof(T) == typeof(Lanes256))
            return As<Lanes256, T>(new Lanes256(Vector256.ConditionalSelect(As<T, Lanes256>(mask).Value, As<T, Lanes256>(ifSet).Value, As<T, Lanes256>(otherwise).Value)));
        return BitConverter.DoubleToInt64Bits(mask[0]) != 0 ? ifSet : otherwise;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static TTo As<TFrom, TTo>(TFrom value) => Unsafe.As<TFrom, TTo>(ref value);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T Scalar<T>(bool set) where T : struct, IDoubleLanes<T> => Bits<T>(set ? -1L : 0L);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T Bits<T>(long bits) where T : struct, IDoubleLanes<T>
    {
        T r = default;
        r[0] = BitConverter.Int64BitsToDouble(bits);
        return r;
    }
}
