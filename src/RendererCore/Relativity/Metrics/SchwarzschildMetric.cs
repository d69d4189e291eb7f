using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// Schwarzschild in Schwarzschild coordinates (t, r, θ, φ): ds² = −F dt² + dr²/F + r²dΩ², F = 1 − 2M/r.
/// Singular at r = 2M and on the axis; use <see cref="KerrSchildMetric.Schwarzschild"/> (the default chart)
/// for rendering. Scene position = r(sinθ cosφ, sinθ sinφ, cosθ). Christoffels are the textbook closed forms.
/// </summary>
public readonly struct SchwarzschildMetric : IMetricField
{
    public readonly double Mass;

    public SchwarzschildMetric(double mass)
    {
        if (!(mass > 0)) throw new ArgumentOutOfRangeException(nameof(mass), "mass must be > 0");
        Mass = mass;
    }

    public MetricChart Chart => MetricChart.Spherical;
    public double HorizonRadius => 2 * Mass;
    /// <summary>r at or inside <see cref="HorizonStop.Radius"/> (photon sphere 3M).</summary>
    public bool IsInsideHorizon(in Vector4d x, double margin) => x[1] <= HorizonStop.Radius(2 * Mass, 3 * Mass, margin);

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return SphericalEmbedding.ToCartesian(x[1], x[2], x[3]);
    }

    public void Metric(in Vector4d x, out Metric4 g)
    {
        double r = x[1], F = 1 - 2 * Mass / r, st = Math.Sin(x[2]);
        g = Metric4.Diagonal(-F, 1 / F, r * r, r * r * st * st);
    }

    public void InverseMetric(in Vector4d x, out Metric4 inverse)
    {
        double r = x[1], F = 1 - 2 * Mass / r, st = Math.Sin(x[2]);
        inverse = Metric4.Diagonal(-1 / F, F, 1 / (r * r), 1 / (r * r * st * st));
    }

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        double r = x[1], M = Mass, F = 1 - 2 * M / r, Fr = 2 * M / (r * r);
        ScalarMath.SinCos(x[2], out double st, out double ct);
        g = Metric4.Diagonal(-F, 1 / F, r * r, r * r * st * st);
        inverse = Metric4.Diagonal(-1 / F, F, 1 / (r * r), 1 / (r * r * st * st));
        dg = default;
        dg[1, 0, 0] = -Fr;
        dg[1, 1, 1] = -Fr / (F * F);
        dg[1, 2, 2] = 2 * r;
        dg[1, 3, 3] = 2 * r * st * st;
        dg[2, 3, 3] = 2 * r * r * st * ct;
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma)
    {
        double r = x[1], M = Mass, F = 1 - 2 * M / r;
        ScalarMath.SinCos(x[2], out double st, out double ct);
        gamma = default;
        gamma[0, 0, 1] = M / (r * r * F);
        gamma[1, 0, 0] = M * F / (r * r);
        gamma[1, 1, 1] = -M / (r * r * F);
        gamma[1, 2, 2] = -r * F;
        gamma[1, 3, 3] = -r * F * st * st;
        gamma[2, 1, 2] = 1 / r;
        gamma[2, 3, 3] = -st * ct;
        gamma[3, 1, 3] = 1 / r;
        gamma[3, 2, 3] = ct / st;
    }

    public Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k)
    {
        Christoffel(in x, out Christoffel4 gamma);
        return gamma.Acceleration(in k);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, 0, 0, 1);
    public double OrbitalRadius(in Vector4d x) => x[1];
    /// <summary>0: never treated as flat (vacuum shortcuts are for Gordon media).</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    public double KeplerianAngularVelocity(double r) => Math.Sqrt(Mass / (r * r * r));

    /// <summary>R = r: sup R = max(|lo|, |hi|), R′ = 1, R″ = 0.</summary>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        SphericalEmbedding.RadiusBounds(lo, hi, out radius, out slope, out bend);
}
