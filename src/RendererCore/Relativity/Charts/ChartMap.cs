using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Charts;

/// <summary>
/// The inverse of <see cref="IMetricField.ToScene"/> for points, and the map of scene vectors to chart
/// components used to aim cameras: a Cartesian chart takes a scene vector v as (0, v); a spherical chart
/// takes its components along the scene's r̂, θ̂, φ̂ divided by √g_rr, √g_θθ, √g_φφ (unit coordinate
/// directions; a wormhole chart flips the radial one on the far side, where outward is decreasing ℓ).
/// Spherical charts are singular on the z axis; use a Cartesian chart (Kerr–Schild) for polar cameras.
/// </summary>
public static class ChartMap
{
    /// <summary>Chart point (t = 0) of a scene position in the ℝ³ copy <paramref name="side"/> (±1; only wormholes have −1).</summary>
    public static Vector4d PointFromScene<TMetric>(in TMetric metric, Double3 p, int side = 1) where TMetric : struct, IMetricField
    {
        if (metric.Chart == MetricChart.Cartesian) return new Vector4d(0, p.X, p.Y, p.Z);
        double r = p.Length();
        if (!(r > 0)) throw new ArgumentException("a spherical chart has no point at its origin");
        double theta = Math.Acos(Math.Clamp(p.Z / r, -1, 1)), phi = Math.Atan2(p.Y, p.X);
        if (metric.Chart == MetricChart.Spherical) return new Vector4d(0, r, theta, phi);
        return new Vector4d(0, (side < 0 ? -1 : 1) * ProperLengthAt(in metric, r), theta, phi);
    }

    /// <summary>ℓ ≥ 0 with areal radius r(ℓ) = <paramref name="r"/> (bisection on the monotone r(|ℓ|)).</summary>
    private static double ProperLengthAt<TMetric>(in TMetric metric, double r) where TMetric : struct, IMetricField
    {
        double Radius(in TMetric m, double l) => m.OrbitalRadius(new Vector4d(0, l, 0.5 * Math.PI, 0));
        TMetric m = metric;
        if (r <= Radius(in m, 0)) throw new ArgumentException($"radius {r} is inside the wormhole throat ({Radius(in m, 0)})");
        double lo = 0, hi = Math.Max(1, r);
        while (Radius(in m, hi) < r) hi *= 2;
        for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; i++)
        {
            double mid = 0.5 * (lo + hi);
            if (Radius(in m, mid) < r) lo = mid; else hi = mid;
        }
        return 0.5 * (lo + hi);
    }

    /// <summary>Chart components (v⁰ = 0) of the scene vector <paramref name="v"/> at chart point <paramref name="x"/>.</summary>
    public static Vector4d VectorFromScene<TMetric>(in TMetric metric, in Vector4d x, Double3 v) where TMetric : struct, IMetricField
    {
        if (metric.Chart == MetricChart.Cartesian) return new Vector4d(0, v.X, v.Y, v.Z);
        ScalarMath.SinCos(x[2], out double st, out double ct);
        ScalarMath.SinCos(x[3], out double sp, out double cp);
        var rHat = new Double3(st * cp, st * sp, ct);
        var thetaHat = new Double3(ct * cp, ct * sp, -st);
        var phiHat = new Double3(-sp, cp, 0);
        metric.Metric(in x, out Metric4 g);
        double radial = Double3.Dot(v, rHat);
        if (metric.Chart == MetricChart.WormholeSpherical && x[1] < 0) radial = -radial;
        return new Vector4d(0, radial / Math.Sqrt(g[1, 1]), Double3.Dot(v, thetaHat) / Math.Sqrt(g[2, 2]),
            Double3.Dot(v, phiHat) / Math.Sqrt(g[3, 3]));
    }
}
