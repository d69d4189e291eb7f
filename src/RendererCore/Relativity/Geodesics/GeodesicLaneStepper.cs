using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using DP = XPrimeRay.RendererCore.Integrators.DormandPrince5<XPrimeRay.RendererCore.Relativity.Geodesics.RayState4>;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// One Dormand–Prince 5(4) step of the geodesic equation (<see cref="GeodesicSystem{TMetric}"/>) for every lane at once,
/// each lane with its own step size: <see cref="DormandPrince5{TState}.Step"/>'s stage sums, solution, error estimate
/// and scaled error norm in the same operation order, so each lane's new state and error norm are the bits the scalar
/// step gives its ray. The stages stay here for <see cref="AdoptLane"/>, which hands one lane's step to a scalar
/// integrator for dense output (segments, disk crossings).
/// </summary>
public struct GeodesicLaneStepper<T> where T : struct, IDoubleLanes<T>
{
    public RayLanes<T> Y0, Y1, K1, K3, K4, K5, K6, K7;
    public T H;

    /// <summary>f(y) = (k, a(x, k), 1) lane by lane.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static RayLanes<T> Derivative<TField>(in TField field, in RayLanes<T> y) where TField : struct, IGeodesicLaneField
    {
        Derivative(in field, in y, out RayLanes<T> d);
        return d;
    }

    /// <summary>
    /// Steps every lane of <paramref name="y"/> by its own <paramref name="h"/>, given f(y) in <paramref name="k1"/>;
    /// returns the new states, and the scaled error norms (≤ 1: the lane's step meets the tolerance).
    /// </summary>
    /// <remarks>
    /// Each stage's input is summed component by component into its destination, in the order of the
    /// scalar step's chain of <see cref="RayState4.AddScaled"/> calls: the chain's intermediate states, nine vectors each,
    /// cost more in copies than the arithmetic.
    /// </remarks>
    public RayLanes<T> Step<TField>(in TField field, in RayLanes<T> y, in RayLanes<T> k1, T h, double absTol, double relTol, out T errorNorm)
        where TField : struct, IGeodesicLaneField
    {
        Y0 = y; K1 = k1; H = h;
        RayLanes<T> s, k2;
        Sum(out s, in y, in k1, h * T.Broadcast(DP.A21));
        Derivative(in field, in s, out k2);
        Sum(out s, in y, in k1, h * T.Broadcast(DP.A31), in k2, h * T.Broadcast(DP.A32));
        Derivative(in field, in s, out K3);
        Sum(out s, in y, in k1, h * T.Broadcast(DP.A41), in k2, h * T.Broadcast(DP.A42), in K3, h * T.Broadcast(DP.A43));
        Derivative(in field, in s, out K4);
        Sum(out s, in y, in k1, h * T.Broadcast(DP.A51), in k2, h * T.Broadcast(DP.A52), in K3, h * T.Broadcast(DP.A53), in K4, h * T.Broadcast(DP.A54));
        Derivative(in field, in s, out K5);
        Sum(out s, in y, in k1, h * T.Broadcast(DP.A61), in k2, h * T.Broadcast(DP.A62), in K3, h * T.Broadcast(DP.A63), in K4, h * T.Broadcast(DP.A64),
            in K5, h * T.Broadcast(DP.A65));
        Derivative(in field, in s, out K6);
        Sum(out Y1, in y, in k1, h * T.Broadcast(DP.B1), in K3, h * T.Broadcast(DP.B3), in K4, h * T.Broadcast(DP.B4), in K5, h * T.Broadcast(DP.B5),
            in K6, h * T.Broadcast(DP.B6));
        Derivative(in field, in Y1, out K7);
        Sum(out s, in k1, in K3, T.Broadcast(DP.E3 / DP.E1), in K4, T.Broadcast(DP.E4 / DP.E1), in K5, T.Broadcast(DP.E5 / DP.E1),
            in K6, T.Broadcast(DP.E6 / DP.E1), in K7, T.Broadcast(DP.E7 / DP.E1));
        errorNorm = T.Abs(h * T.Broadcast(DP.E1)) * ErrorNorm(in s, in Y1, in y, T.Broadcast(absTol), T.Broadcast(relTol));
        return Y1;
    }

    /// <summary>f(y) into <paramref name="d"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Derivative<TField>(in TField field, in RayLanes<T> y, out RayLanes<T> d) where TField : struct, IGeodesicLaneField
    {
        d.X0 = y.K0; d.X1 = y.K1; d.X2 = y.K2; d.X3 = y.K3;
        field.Acceleration(y.X1, y.X2, y.X3, y.K0, y.K1, y.K2, y.K3, out d.K0, out d.K1, out d.K2, out d.K3);
        d.Lambda = T.Broadcast(1);
    }

    /// <summary>The nine components of a state, in declaration order (λ last), as one run of <typeparamref name="T"/>.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static ref T At(in RayLanes<T> s, int i) => ref Unsafe.Add(ref Unsafe.AsRef(in s.X0), i);

    private const int Components = 9;

    // y + a·ca (+ b·cb …), summed left to right as the scalar chain y.AddScaled(a, ca).AddScaled(b, cb)… does.
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Sum(out RayLanes<T> s, in RayLanes<T> y, in RayLanes<T> a, T ca)
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components; i++) At(in s, i) = At(in y, i) + At(in a, i) * ca;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Sum(out RayLanes<T> s, in RayLanes<T> y, in RayLanes<T> a, T ca, in RayLanes<T> b, T cb)
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components; i++) At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Sum(out RayLanes<T> s, in RayLanes<T> y, in RayLanes<T> a, T ca, in RayLanes<T> b, T cb, in RayLanes<T> c, T cc)
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components; i++) At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb + At(in c, i) * cc;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Sum(out RayLanes<T> s, in RayLanes<T> y, in RayLanes<T> a, T ca, in RayLanes<T> b, T cb, in RayLanes<T> c, T cc,
        in RayLanes<T> d, T cd)
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components; i++) At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb + At(in c, i) * cc + At(in d, i) * cd;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Sum(out RayLanes<T> s, in RayLanes<T> y, in RayLanes<T> a, T ca, in RayLanes<T> b, T cb, in RayLanes<T> c, T cc,
        in RayLanes<T> d, T cd, in RayLanes<T> e, T ce)
    {
        Unsafe.SkipInit(out s);
        for (int i = 0; i < Components; i++)
            At(in s, i) = At(in y, i) + At(in a, i) * ca + At(in b, i) * cb + At(in c, i) * cc + At(in d, i) * cd + At(in e, i) * ce;
    }

    /// <summary><see cref="RayState4.ErrorNorm"/> lane by lane, components in its order (λ, x^μ, k^μ).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T ErrorNorm(in RayLanes<T> e, in RayLanes<T> a, in RayLanes<T> b, T absTol, T relTol)
    {
        T m = Component(e.Lambda, a.Lambda, b.Lambda, absTol, relTol);
        m = T.MaxOrNaN(m, Component(e.X0, a.X0, b.X0, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.X1, a.X1, b.X1, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.X2, a.X2, b.X2, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.X3, a.X3, b.X3, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.K0, a.K0, b.K0, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.K1, a.K1, b.K1, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.K2, a.K2, b.K2, absTol, relTol));
        return T.MaxOrNaN(m, Component(e.K3, a.K3, b.K3, absTol, relTol));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T Component(T e, T a, T b, T absTol, T relTol) => T.Abs(e) / (absTol + relTol * T.MaxOrNaN(T.Abs(a), T.Abs(b)));

    /// <summary>
    /// Hands lane <paramref name="lane"/>'s last step to <paramref name="scalar"/> (its start carrying null drift
    /// <paramref name="drift"/>), which then interpolates it exactly as if it had taken the step itself.
    /// </summary>
    public readonly void AdoptLane(int lane, double drift, ref DP scalar) =>
        scalar.Adopt(Y0.Get(lane, drift), Y1.Get(lane, drift), K1.Get(lane, 0), K3.Get(lane, 0), K4.Get(lane, 0), K5.Get(lane, 0),
            K6.Get(lane, 0), K7.Get(lane, 0), H[lane]);
}
