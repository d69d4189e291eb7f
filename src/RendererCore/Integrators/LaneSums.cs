using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Linear combinations of lane-parallel states — structs made only of fields of <typeparamref name="T"/>, one per
/// component (struct-of-arrays over rays) — component by component: y + a·ca (+ b·cb …), summed left to right as a
/// scalar state's chain <c>y.AddScaled(a, ca).AddScaled(b, cb)…</c> does, so every lane keeps the scalar step's bits.
/// The Runge–Kutta stage sums of every lane stepper (GRIN and geodesic) are these.
/// </summary>
public static class LaneSums<T> where T : struct, IDoubleLanes<T>
{
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static ref T At<TState>(in TState s, int i) where TState : struct => ref Unsafe.Add(ref Unsafe.As<TState, T>(ref Unsafe.AsRef(in s)), i);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static int Components<TState>() where TState : struct => Unsafe.SizeOf<TState>() / Unsafe.SizeOf<T>();

    /// <summary>s = y + a·ca.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Sum<TState>(out TState s, in TState y, in TState a, T ca) where TState : struct
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components<TState>(); i++) At(in s, i) = At(in y, i) + At(in a, i) * ca;
    }

    /// <summary>s = y + a·ca + b·cb.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Sum<TState>(out TState s, in TState y, in TState a, T ca, in TState b, T cb) where TState : struct
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components<TState>(); i++) At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb;
    }

    /// <summary>s = y + a·ca + b·cb + c·cc.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Sum<TState>(out TState s, in TState y, in TState a, T ca, in TState b, T cb, in TState c, T cc) where TState : struct
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components<TState>(); i++) At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb + At(in c, i) * cc;
    }

    /// <summary>s = y + a·ca + b·cb + c·cc + d·cd.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Sum<TState>(out TState s, in TState y, in TState a, T ca, in TState b, T cb, in TState c, T cc, in TState d, T cd) where TState : struct
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components<TState>(); i++) At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb + At(in c, i) * cc + At(in d, i) * cd;
    }

    /// <summary>s = y + a·ca + b·cb + c·cc + d·cd + e·ce.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Sum<TState>(out TState s, in TState y, in TState a, T ca, in TState b, T cb, in TState c, T cc, in TState d, T cd,
        in TState e, T ce) where TState : struct
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components<TState>(); i++)
            At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb + At(in c, i) * cc + At(in d, i) * cd + At(in e, i) * ce;
    }
}
