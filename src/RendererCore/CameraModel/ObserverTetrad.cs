using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.CameraModel;

/// <summary>
/// An observer's orthonormal frame at one chart point: e₀ = u (4-velocity, g(u,u) = −1) and spatial axes
/// right, up, forward (g(e_i, e_j) = δ_ij, all g-orthogonal to u).
/// </summary>
/// <remarks>
/// Built by Gram–Schmidt on the metric at the point: the camera's scene axes are mapped to chart vectors
/// (<see cref="ChartMap.VectorFromScene"/>), projected orthogonally to u, and orthonormalised in the order
/// forward, up, right. So the optical axis is exactly the (projected) scene forward, "up" stays in the
/// plane of forward and scene up, and the frame keeps the camera's handedness. A pixel's local unit direction
/// n = (n_right, n_up, n_forward) then gives the photon momentum k = s·e₀ + n^i e_i (s = −1: traced back
/// from the camera, past-directed; the physical photon arrives along −n with energy −g(k_phys, u) = 1).
/// </remarks>
public struct ObserverTetrad
{
    /// <summary>The chart point the frame lives at.</summary>
    public Vector4d Position;
    /// <summary>4-velocity u (= e₀) and the spatial axes, contravariant chart components.</summary>
    public Vector4d U, Right, Up, Forward;

    /// <summary>
    /// The frame of a <paramref name="kind"/> observer at <paramref name="x"/> looking along the scene vectors
    /// <paramref name="forward"/> and <paramref name="up"/>. <paramref name="orbitRadius"/> sets Ω for
    /// <see cref="ObserverKind.Circular"/> (≤ 0: the orbital radius of x).
    /// </summary>
    /// <exception cref="InvalidOperationException">The observer cannot exist there (its 4-velocity is not timelike),
    /// or the axes are degenerate.</exception>
    public static ObserverTetrad Build<TMetric>(in TMetric metric, in Vector4d x, ObserverKind kind, Double3 forward, Double3 up,
        double orbitRadius = 0) where TMetric : struct, IMetricField
    {
        metric.Metric(in x, out Metric4 g);
        Vector4d u = FourVelocity(in metric, in g, in x, kind, orbitRadius);
        var right = Double3.Cross(forward, up);
        var t = new ObserverTetrad { Position = x, U = u };
        t.Forward = Orthonormal(in g, ChartMap.VectorFromScene(in metric, in x, forward), in u, default, default);
        t.Up = Orthonormal(in g, ChartMap.VectorFromScene(in metric, in x, up), in u, in t.Forward, default);
        t.Right = Orthonormal(in g, ChartMap.VectorFromScene(in metric, in x, right), in u, in t.Forward, in t.Up);
        return t;
    }

    /// <summary>Unit 4-velocity of the observer (future-directed), or an exception where it is not timelike.</summary>
    public static Vector4d FourVelocity<TMetric>(in TMetric metric, in Metric4 g, in Vector4d x, ObserverKind kind, double orbitRadius)
        where TMetric : struct, IMetricField
    {
        if (TryFourVelocity(in metric, in g, in x, kind, orbitRadius, out Vector4d u, out double n)) return u;
        throw new InvalidOperationException(kind == ObserverKind.Static
            ? "a static observer cannot exist here (inside the ergosphere or horizon): use the zamo observer"
            : $"a {kind} observer cannot exist here: its 4-velocity is not timelike (g(u,u) = {n:G4})");
    }

    /// <summary>As <see cref="FourVelocity"/>, without throwing (hot paths: disk emitters); false where u is not timelike.</summary>
    public static bool TryFourVelocity<TMetric>(in TMetric metric, in Metric4 g, in Vector4d x, ObserverKind kind, double orbitRadius,
        out Vector4d u, out double norm) where TMetric : struct, IMetricField
    {
        var xiT = new Vector4d(1, 0, 0, 0);
        Vector4d xiPhi = metric.AxialKillingVector(in x);
        double gtp = g.Dot(in xiT, in xiPhi), gpp = g.Norm(in xiPhi);
        double omega = kind switch
        {
            ObserverKind.Zamo => gpp > 1e-300 ? -gtp / gpp : 0,
            ObserverKind.Circular => metric.KeplerianAngularVelocity(orbitRadius > 0 ? orbitRadius : metric.OrbitalRadius(in x)),
            _ => 0,
        };
        u = Vector4d.AddScaled(in xiT, in xiPhi, omega);
        norm = g.Norm(in u);
        if (!(norm < 0)) return false;
        u = u * (1 / Math.Sqrt(-norm));
        return true;
    }

    private static Vector4d Orthonormal(in Metric4 g, Vector4d v, in Vector4d u, in Vector4d e1, in Vector4d e2)
    {
        v = Vector4d.AddScaled(in v, in u, g.Dot(in v, in u)); // g(u,u) = −1
        v = Vector4d.AddScaled(in v, in e1, -g.Dot(in v, in e1));
        v = Vector4d.AddScaled(in v, in e2, -g.Dot(in v, in e2));
        double n = g.Norm(in v);
        if (!(n > 1e-24)) throw new InvalidOperationException("camera axes are degenerate in the observer's frame (forward parallel to up?)");
        return v * (1 / Math.Sqrt(n));
    }

    /// <summary>
    /// Photon momentum for the local unit direction (right, up, forward components):
    /// k = <paramref name="timeDirection"/>·e₀ + n^i e_i (−1 traces back from the camera).
    /// </summary>
    public readonly Vector4d Momentum(Double3 local, int timeDirection = -1)
    {
        Double3 n = local.Normalized();
        Vector4d k = U * timeDirection;
        k = Vector4d.AddScaled(in k, in Right, n.X);
        k = Vector4d.AddScaled(in k, in Up, n.Y);
        return Vector4d.AddScaled(in k, in Forward, n.Z);
    }

    /// <summary>The local unit direction (right, up, forward) of a spatial momentum k as this observer measures it.</summary>
    public readonly Double3 LocalDirection<TMetric>(in TMetric metric, in Vector4d k) where TMetric : struct, IMetricField
    {
        metric.Metric(in Position, out Metric4 g);
        var d = new Double3(g.Dot(in k, in Right), g.Dot(in k, in Up), g.Dot(in k, in Forward));
        return d.Normalized();
    }
}
