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
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A21));
        Derivative(in field, in s, out k2);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A31), in k2, h * T.Broadcast(DP.A32));
        Derivative(in field, in s, out K3);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A41), in k2, h * T.Broadcast(DP.A42), in K3, h * T.Broadcast(DP.A43));
        Derivative(in field, in s, out K4);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A51), in k2, h * T.Broadcast(DP.A52), in K3, h * T.Broadcast(DP.A53), in K4, h * T.Broadcast(DP.A54));
        Derivative(in field, in s, out K5);
        LaneSums<T>.Sum(out s, in y, in k1, h * T.Broadcast(DP.A61), in k2, h * T.Broadcast(DP.A62), in K3, h * T.Broadcast(DP.A63), in K4, h * T.Broadcast(DP.A64),
            in K5, h * T.Broadcast(DP.A65));
        Derivative(in field, in s, out K6);
        LaneSums<T>.Sum(out Y1, in y, in k1, h * T.Broadcast(DP.B1), in K3, h * T.Broadcast(DP.B3), in K4, h * T.Broadcast(DP.B4), in K5, h * T.Broadcast(DP.B5),
            in K6, h * T.Broadcast(DP.B6));
        Derivative(in field, in Y1, out K7);
        LaneSums<T>.Sum(out s, in k1, in K3, T.Broadcast(DP.E3 / DP.E1), in K4, T.Broadcast(DP.E4 / DP.E1), in K5, T.Broadcast(DP.E5 / DP.E1),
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
    /// The scene segment of every lane's whole last step in a Cartesian chart whose scene point is (x, y, z) (Kerr–Schild),
    /// from scene start (<paramref name="ax"/>, <paramref name="ay"/>, <paramref name="az"/>): the dense output at θ = ¼, ½, ¾
    /// (<see cref="DormandPrince5{TState}.Interpolate"/>), the polyline length and <see cref="GeodesicEnvelope.CartesianRadius"/>,
    /// in the scalar code's operation order, so the transport need not hand the lane to a scalar integrator.
    /// </summary>
    public readonly void Segment(T ax, T ay, T az, double tolerance, out LaneSegment<T> segment)
    {
        T h = H;
        DenseX(in Y0.X1, in Y1.X1, in K1.X1, in K3.X1, in K4.X1, in K5.X1, in K6.X1, in K7.X1, h, out T p1x, out T p2x, out T p3x);
        DenseX(in Y0.X2, in Y1.X2, in K1.X2, in K3.X2, in K4.X2, in K5.X2, in K6.X2, in K7.X2, h, out T p1y, out T p2y, out T p3y);
        DenseX(in Y0.X3, in Y1.X3, in K1.X3, in K3.X3, in K4.X3, in K5.X3, in K6.X3, in K7.X3, h, out T p1z, out T p2z, out T p3z);
        T bx = Y1.X1, by = Y1.X2, bz = Y1.X3;
        T polyline = Length(p1x - ax, p1y - ay, p1z - az) + Length(p2x - p1x, p2y - p1y, p2z - p1z) + Length(p3x - p2x, p3y - p2y, p3z - p2z)
            + Length(bx - p3x, by - p3y, bz - p3z);
        T one = T.Broadcast(1);
        T allowance = T.Broadcast(tolerance) * Length(T.MaxOrNaN(T.Abs(ax), T.Abs(bx)) + one, T.MaxOrNaN(T.Abs(ay), T.Abs(by)) + one,
            T.MaxOrNaN(T.Abs(az), T.Abs(bz)) + one);
        T deviation = ChordDeviationBound(p1x - ax, p1y - ay, p1z - az, p2x - ax, p2y - ay, p2z - az, p3x - ax, p3y - ay, p3z - az, bx - ax, by - ay, bz - az);
        segment.Q3X = p3x; segment.Q3Y = p3y; segment.Q3Z = p3z;
        segment.Polyline = polyline;
        segment.Radius = (deviation + allowance) * T.Broadcast(1 + Transport.EnvelopeBound.RelativeSlack)
            + T.Broadcast(Transport.EnvelopeBound.AbsoluteSlack) * (one + polyline);
    }

    /// <summary>One spatial component of <see cref="DormandPrince5{TState}"/>'s continuous extension at θ = ¼, ½, ¾.</summary>
    /// <remarks>
    /// Not inlined, nor is <see cref="ChordDeviationBound"/>: in one body the JIT runs out of locals for inlining and leaves
    /// the lane operators as calls.
    /// </remarks>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static void DenseX(in T y0, in T y1, in T k1, in T k3, in T k4, in T k5, in T k6, in T k7, T h, out T at1, out T at2, out T at3)
    {
        T minusOne = T.Broadcast(-1.0);
        T delta = y1 + y0 * minusOne;
        T r3 = y0 + k1 * h + y1 * minusOne;
        T r4 = delta + k7 * -h + r3 * minusOne;
        T direction = k1 + k3 * T.Broadcast(DP.D3 / DP.D1) + k4 * T.Broadcast(DP.D4 / DP.D1) + k5 * T.Broadcast(DP.D5 / DP.D1)
            + k6 * T.Broadcast(DP.D6 / DP.D1) + k7 * T.Broadcast(DP.D7 / DP.D1);
        T r5 = T.Broadcast(0) + direction * (h * T.Broadcast(DP.D1));
        at1 = Interpolate(y0, delta, r3, r4, r5, 0.25);
        at2 = Interpolate(y0, delta, r3, r4, r5, 0.5);
        at3 = Interpolate(y0, delta, r3, r4, r5, 0.75);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T Interpolate(T y0, T delta, T r3, T r4, T r5, double theta)
    {
        T t = T.Broadcast(theta), rest = T.Broadcast(1.0 - theta);
        T inner = r4 + r5 * rest;
        inner = r3 + inner * t;
        inner = delta + inner * rest;
        return y0 + inner * t;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T Length(T x, T y, T z) => T.Sqrt(x * x + y * y + z * z);

    /// <summary><see cref="Common.BernsteinQuartic.ChordDeviationBound"/> from the differences d1…d4 = v1…v4 − v0.</summary>
    [MethodImpl(MethodImplOptions.NoInlining)]
    private static T ChordDeviationBound(T d1x, T d1y, T d1z, T d2x, T d2y, T d2z, T d3x, T d3y, T d3z, T d4x, T d4y, T d4z)
    {
        T len2 = d4x * d4x + d4y * d4y + d4z * d4z, inv = T.IfPositive(len2, T.Broadcast(1) / len2, T.Broadcast(0));
        T c4 = T.Broadcast(4), c3 = T.Broadcast(3), c43 = T.Broadcast(4.0 / 3), c14 = T.Broadcast(0.25);
        T d = DistanceSquared(d1x * c4 - d2x * c3 + d3x * c43 - d4x * c14, d1y * c4 - d2y * c3 + d3y * c43 - d4y * c14,
            d1z * c4 - d2z * c3 + d3z * c43 - d4z * c14, d4x, d4y, d4z, inv);
        T c60 = T.Broadcast(60), c32 = T.Broadcast(32), c65 = T.Broadcast(6.5), c19 = T.Broadcast(1.0 / 9);
        d = T.MaxOrNaN(d, DistanceSquared((d2x * c60 - (d1x + d3x) * c32 + d4x * c65) * c19, (d2y * c60 - (d1y + d3y) * c32 + d4y * c65) * c19,
            (d2z * c60 - (d1z + d3z) * c32 + d4z * c65) * c19, d4x, d4y, d4z, inv));
        T c1312 = T.Broadcast(13.0 / 12);
        return T.Sqrt(T.MaxOrNaN(d, DistanceSquared(d1x * c43 - d2x * c3 + d3x * c4 - d4x * c1312, d1y * c43 - d2y * c3 + d3y * c4 - d4y * c1312,
            d1z * c43 - d2z * c3 + d3z * c4 - d4z * c1312, d4x, d4y, d4z, inv)));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static T DistanceSquared(T fx, T fy, T fz, T abx, T aby, T abz, T invLength2)
    {
        T t = T.Clamp01((fx * abx + fy * aby + fz * abz) * invLength2);
        T ex = fx - abx * t, ey = fy - aby * t, ez = fz - abz * t;
        return ex * ex + ey * ey + ez * ez;
    }

    /// <summary>
    /// Hands lane <paramref name="lane"/>'s last step to <paramref name="scalar"/> (its start carrying null drift
    /// <paramref name="drift"/>), which then interpolates it exactly as if it had taken the step itself.
    /// </summary>
    public readonly void AdoptLane(int lane, double drift, ref DP scalar) =>
        scalar.Adopt(Y0.Get(lane, drift), Y1.Get(lane, drift), K1.Get(lane, 0), K3.Get(lane, 0), K4.Get(lane, 0), K5.Get(lane, 0),
            K6.Get(lane, 0), K7.Get(lane, 0), H[lane]);
}
