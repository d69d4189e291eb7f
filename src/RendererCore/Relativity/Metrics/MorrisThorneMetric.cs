using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// A static spherically symmetric (Morris–Thorne) wormhole in coordinates (t, ℓ, θ, φ):
/// ds² = −e^{2Φ(ℓ)}dt² + dℓ² + r(ℓ)²(dθ² + sin²θ dφ²), with r and Φ from <typeparamref name="TProfile"/>.
/// Regular at the throat ℓ = 0; singular on the axis sinθ = 0 (as any spherical chart). Scene map: the side
/// sign(ℓ) (ℓ = 0 counts as +1) picks one of two ℝ³ copies, and within it the position is
/// r(ℓ)(sinθ cosφ, sinθ sinφ, cosθ). No horizon.
/// </summary>
public readonly struct MorrisThorneMetric<TProfile> : IMetricField where TProfile : struct, IWormholeProfile
{
    public readonly TProfile Profile;

    public MorrisThorneMetric(TProfile profile) { Profile = profile; }

    public MetricChart Chart => MetricChart.WormholeSpherical;
    public double HorizonRadius => 0;
    public bool IsInsideHorizon(in Vector4d x, double margin) => false;

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = x[1] < 0 ? -1 : 1;
        return SphericalEmbedding.ToCartesian(Profile.Radius(x[1], out _), x[2], x[3]);
    }

    public void Metric(in Vector4d x, out Metric4 g)
    {
        double r = Profile.Radius(x[1], out _), phi = Profile.Redshift(x[1], out _), st = Math.Sin(x[2]);
        g = Metric4.Diagonal(-Math.Exp(2 * phi), 1, r * r, r * r * st * st);
    }

    public void InverseMetric(in Vector4d x, out Metric4 inverse)
    {
        double r = Profile.Radius(x[1], out _), phi = Profile.Redshift(x[1], out _), st = Math.Sin(x[2]);
        inverse = Metric4.Diagonal(-Math.Exp(-2 * phi), 1, 1 / (r * r), 1 / (r * r * st * st));
    }

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        double r = Profile.Radius(x[1], out double rl), phi = Profile.Redshift(x[1], out double phil);
        ScalarMath.SinCos(x[2], out double st, out double ct);
        double e2 = Math.Exp(2 * phi);
        g = Metric4.Diagonal(-e2, 1, r * r, r * r * st * st);
        inverse = Metric4.Diagonal(-1 / e2, 1, 1 / (r * r), 1 / (r * r * st * st));
        dg = default;
        dg[1, 0, 0] = -2 * phil * e2;
        dg[1, 2, 2] = 2 * r * rl;
        dg[1, 3, 3] = 2 * r * rl * st * st;
        dg[2, 3, 3] = 2 * r * r * st * ct;
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma)
    {
        double r = Profile.Radius(x[1], out double rl);
        Profile.Redshift(x[1], out double phil);
        double e2 = Math.Exp(2 * Profile.Redshift(x[1], out _));
        ScalarMath.SinCos(x[2], out double st, out double ct);
        gamma = default;
        gamma[0, 0, 1] = phil;
        gamma[1, 0, 0] = phil * e2;
        gamma[1, 2, 2] = -r * rl;
        gamma[1, 3, 3] = -r * rl * st * st;
        gamma[2, 1, 2] = rl / r;
        gamma[2, 3, 3] = -st * ct;
        gamma[3, 1, 3] = rl / r;
        gamma[3, 2, 3] = ct / st;
    }

    public Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k)
    {
        Christoffel(in x, out Christoffel4 gamma);
        return gamma.Acceleration(in k);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, 0, 0, 1);
    public double OrbitalRadius(in Vector4d x) => Profile.Radius(x[1], out _);

    /// <summary>0: never treated as flat (vacuum shortcuts are for Gordon media).</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    /// <summary>0: with the redshift function Φ ≡ 0 of both bundled profiles no circular geodesic has Ω ≠ 0 (general Φ: not provided).</summary>
    public double KeplerianAngularVelocity(double r) => 0;

    /// <summary>R = r(ℓ): the profile's bounds.</summary>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        Profile.RadiusBounds(lo, hi, out radius, out slope, out bend);
}
