using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;
using DP = XPrimeRay.RendererCore.Integrators.DormandPrince5<XPrimeRay.RendererCore.Transport.Grin.GrinState>;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// One Dormand–Prince 5(4) step of the ray equation (<see cref="GrinRaySystem{TField}"/>) for every lane at once, each lane
/// with its own σ-step: <see cref="DormandPrince5{TState}.Step"/>'s stage sums, solution, error estimate and scaled error
/// norm in the same operation order over <see cref="FieldLanes"/>, so each lane's new state and error norm are the bits the
/// scalar step gives its ray. The last stage's n and ∇n (at the new state) stay here for the transport, which reads them
/// after an accepted step as the scalar loop reads <c>IndexAt</c> there.
/// </summary>
public struct GrinLaneStepper<T> where T : struct, IDoubleLanes<T>
{
    /// <summary>The new states and f there (the next step's first stage, first same as last).</summary>
    public GrinStateLanes<T> Y1, K7;

    /// <summary>n and ∇n at <see cref="Y1"/>.</summary>
    public T N1, Gx1, Gy1, Gz1;

    /// <summary>f(y) = (p, n∇n, |p|) lane by lane, with n and ∇n at y.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static void Derivative(in FieldLanes field, in GrinStateLanes<T> y, out GrinStateLanes<T> d, out T n, out T gx, out T gy, out T gz)
    {
        field.IndexAt(y.X, y.Y, y.Z, out n, out gx, out gy, out gz);
        d.X = y.Px; d.Y = y.Py; d.Z = y.Pz;
        d.Px = gx * n; d.Py = gy * n; d.Pz = gz * n;
        d.S = T.Sqrt(y.Px * y.Px + y.Py * y.Py + y.Pz * y.Pz);
    }

    /// <summary>
    /// Steps every lane of <paramref name="y"/> by its own <paramref name="h"/>, given f(y) in <paramref name="k1"/>;
    /// returns the scaled error norms (≤ 1: the lane's step meets the tolerance). The new states are <see cref="Y1"/>.
    /// </summary>
    public void Step(in FieldLanes field, in GrinStateLanes<T> y, in GrinStateLanes<T> k1, T h, double absTol, double relTol, out T errorNorm)
    {
        GrinStateLanes<T> s, k2, k3, k4, k5, k6;
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A21));
        Derivative(in field, in s, out k2, out _, out _, out _, out _);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A31), in k2, h * T.Broadcast(DP.A32));
        Derivative(in field, in s, out k3, out _, out _, out _, out _);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A41), in k2, h * T.Broadcast(DP.A42), in k3, h * T.Broadcast(DP.A43));
        Derivative(in field, in s, out k4, out _, out _, out _, out _);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A51), in k2, h * T.Broadcast(DP.A52), in k3, h * T.Broadcast(DP.A53), in k4, h * T.Broadcast(DP.A54));
        Derivative(in field, in s, out k5, out _, out _, out _, out _);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A61), in k2, h * T.Broadcast(DP.A62), in k3, h * T.Broadcast(DP.A63), in k4, h * T.Broadcast(DP.A64),
            in k5, h * T.Broadcast(DP.A65));
        Derivative(in field, in s, out k6, out _, out _, out _, out _);
        LaneSums<T>.Sum(out Y1, in y, in k1, h * T.Broadcast(DP.B1), in k3, h * T.Broadcast(DP.B3), in k4, h * T.Broadcast(DP.B4), in k5, h * T.Broadcast(DP.B5),
            in k6, h * T.Broadcast(DP.B6));
        Derivative(in field, in Y1, out K7, out N1, out Gx1, out Gy1, out Gz1);
        LaneSums<T>.Sum(out s, in k1, in k3, T.Broadcast(DP.E3 / DP.E1), in k4, T.Broadcast(DP.E4 / DP.E1), in k5, T.Broadcast(DP.E5 / DP.E1),
            in k6, T.Broadcast(DP.E6 / DP.E1), in K7, T.Broadcast(DP.E7 / DP.E1));
        errorNorm = T.Abs(h * T.Broadcast(DP.E1)) * ErrorNorm(in s, in Y1, in y, T.Broadcast(absTol), T.Broadcast(relTol));
    }

    /// <summary><see cref="GrinState.ErrorNorm"/> lane by lane, components in its order (x, p, s); its leading max with 0 is the first component itself.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T ErrorNorm(in GrinStateLanes<T> e, in GrinStateLanes<T> a, in GrinStateLanes<T> b, T absTol, T relTol)
    {
        T m = Component(e.X, a.X, b.X, absTol, relTol);
        m = T.MaxOrNaN(m, Component(e.Y, a.Y, b.Y, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.Z, a.Z, b.Z, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.Px, a.Px, b.Px, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.Py, a.Py, b.Py, absTol, relTol));
        m = T.MaxOrNaN(m, Component(e.Pz, a.Pz, b.Pz, absTol, relTol));
        return T.MaxOrNaN(m, Component(e.S, a.S, b.S, absTol, relTol));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T Component(T e, T a, T b, T absTol, T relTol) => T.Abs(e) / (absTol + relTol * T.MaxOrNaN(T.Abs(a), T.Abs(b)));
}
