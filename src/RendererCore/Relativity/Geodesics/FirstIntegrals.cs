using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Constants of motion of a geodesic in a stationary, axisymmetric spacetime: energy E = −p_t, axial angular
/// momentum L_z (p_φ; in Cartesian charts x p_y − y p_x), Carter's constant Q (Kerr only, NaN otherwise) and
/// the null norm g(k, k).
/// </summary>
public readonly struct FirstIntegrals
{
    public readonly double Energy, AngularMomentumZ, Carter, NullNorm;

    public FirstIntegrals(double energy, double angularMomentumZ, double carter, double nullNorm)
    {
        Energy = energy; AngularMomentumZ = angularMomentumZ; Carter = carter; NullNorm = nullNorm;
    }

    /// <summary>Impact parameter b = L_z/E.</summary>
    public double ImpactParameter => AngularMomentumZ / Energy;

    /// <summary>E, L_z and g(k,k) of a state with contravariant K in any chart; Q = NaN.</summary>
    public static FirstIntegrals Of<TMetric>(in TMetric metric, in RayState4 s) where TMetric : struct, IMetricField
    {
        metric.Metric(in s.X, out Metric4 g);
        Vector4d p = g.Apply(in s.K);
        return new FirstIntegrals(-p[0], AxialMomentum(metric.Chart, in s.X, in p), double.NaN, g.Norm(in s.K));
    }

    /// <summary>L_z from the covariant momentum: p_φ in spherical charts, x p_y − y p_x in Cartesian ones.</summary>
    public static double AxialMomentum(MetricChart chart, in Vector4d x, in Vector4d p) =>
        chart == MetricChart.Cartesian ? x[1] * p[2] - x[2] * p[1] : p[3];

    /// <summary>
    /// Kerr–Schild state (contravariant K): E, L_z = x p_y − y p_x and Carter's constant in its Boyer–Lindquist
    /// form Q = p_θ² + cos²θ (L_z²/sin²θ − a²E²) (null geodesics), with r the BL radius, cosθ = z/r, and
    /// p_θ = p_μ ∂x^μ/∂θ = cotθ (x p_x + y p_y) − r sinθ p_z (the KS t and azimuth do not depend on θ).
    /// Undefined exactly on the spin axis (sinθ = 0).
    /// </summary>
    public static FirstIntegrals OfKerr(in KerrSchildMetric metric, in RayState4 s)
    {
        metric.Metric(in s.X, out Metric4 g);
        Vector4d p = g.Apply(in s.K);
        double x = s.X[1], y = s.X[2], z = s.X[3];
        double e = -p[0], lz = x * p[2] - y * p[1];
        double r = metric.RadiusAt(x, y, z);
        double ct = z / r, s2 = Math.Max(0, 1 - ct * ct), st = Math.Sqrt(s2);
        double ptheta = ct / st * (x * p[1] + y * p[2]) - r * st * p[3];
        double q = ptheta * ptheta + ct * ct * (lz * lz / s2 - metric.Spin * metric.Spin * e * e);
        return new FirstIntegrals(e, lz, q, g.Norm(in s.K));
    }

    /// <summary>
    /// Cartesian Boyer–Lindquist state (contravariant K): E, L_z = X p_Y − Y p_X and Q = p_θ² + cos²θ (L_z²/sin²θ − a²E²) with
    /// r = |X|, cosθ = Z/r and p_θ = p_i ∂X^i/∂θ = cotθ (X p_X + Y p_Y) − r sinθ p_Z. Undefined exactly on the spin axis.
    /// </summary>
    public static FirstIntegrals OfKerr(in CartesianBoyerLindquistKerrMetric metric, in RayState4 s)
    {
        metric.Metric(in s.X, out Metric4 g);
        Vector4d p = g.Apply(in s.K);
        double x = s.X[1], y = s.X[2], z = s.X[3];
        double e = -p[0], lz = x * p[2] - y * p[1];
        double r = CartesianBoyerLindquistKerrMetric.RadiusAt(in s.X);
        double ct = z / r, s2 = Math.Max(0, 1 - ct * ct), st = Math.Sqrt(s2);
        double ptheta = ct / st * (x * p[1] + y * p[2]) - r * st * p[3];
        double q = ptheta * ptheta + ct * ct * (lz * lz / s2 - metric.Spin * metric.Spin * e * e);
        return new FirstIntegrals(e, lz, q, g.Norm(in s.K));
    }

    /// <summary>Boyer–Lindquist state (contravariant K): E = −p_t, L_z = p_φ, Q = p_θ² + cos²θ(L_z²/sin²θ − a²E²).</summary>
    public static FirstIntegrals OfKerr(in BoyerLindquistKerrMetric metric, in RayState4 s)
    {
        metric.Metric(in s.X, out Metric4 g);
        Vector4d p = g.Apply(in s.K);
        ScalarMath.SinCos(s.X[2], out double st, out double ct);
        double e = -p[0], lz = p[3];
        double q = p[2] * p[2] + ct * ct * (lz * lz / (st * st) - metric.Spin * metric.Spin * e * e);
        return new FirstIntegrals(e, lz, q, g.Norm(in s.K));
    }
}
