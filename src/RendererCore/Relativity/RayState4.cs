using System;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Relativity;

/// <summary>
/// Integration state of a geodesic: chart position x^μ, momentum K (the tangent k^μ = dx/dλ for
/// <see cref="GeodesicSystem{TMetric}"/>, the covariant p_μ for <see cref="HamiltonianGeodesicSystem{TMetric}"/>),
/// affine parameter λ, and the largest |g(k,k)| seen so far (set by transports and projectors, not integrated:
/// systems return 0 for it, so integrators carry it through unchanged). Position part: X, λ, drift;
/// momentum part: K.
/// </summary>
public struct RayState4 : IStateVector<RayState4>
{
    public Vector4d X;
    public Vector4d K;
    public double Lambda;
    /// <summary>max |g(k, k)| observed along the ray (null-constraint drift; 0 for an exact null ray).</summary>
    public double ConstraintDrift;

    public RayState4(in Vector4d x, in Vector4d k, double lambda = 0, double constraintDrift = 0)
    {
        X = x; K = k; Lambda = lambda; ConstraintDrift = constraintDrift;
    }

    public readonly RayState4 AddScaled(in RayState4 d, double h) =>
        new(Vector4d.AddScaled(in X, in d.X, h), Vector4d.AddScaled(in K, in d.K, h), Lambda + h * d.Lambda,
            ConstraintDrift + h * d.ConstraintDrift);

    public readonly RayState4 PositionPart() => new(in X, default, Lambda, ConstraintDrift);
    public readonly RayState4 MomentumPart() => new(default, in K, 0, 0);

    /// <summary>Scaled max-norm over x^μ, K and λ (the drift diagnostic is not error-controlled).</summary>
    public readonly double ErrorNorm(in RayState4 error, in RayState4 other, double absTol, double relTol)
    {
        double m = Component(error.Lambda, Lambda, other.Lambda, absTol, relTol);
        for (int i = 0; i < 4; i++)
        {
            m = Math.Max(m, Component(error.X[i], X[i], other.X[i], absTol, relTol));
            m = Math.Max(m, Component(error.K[i], K[i], other.K[i], absTol, relTol));
        }
        return m;
    }

    private static double Component(double e, double a, double b, double absTol, double relTol) =>
        Math.Abs(e) / (absTol + relTol * Math.Max(Math.Abs(a), Math.Abs(b)));

    public readonly bool IsFinite() => X.IsFinite() && K.IsFinite() && double.IsFinite(Lambda);
}
