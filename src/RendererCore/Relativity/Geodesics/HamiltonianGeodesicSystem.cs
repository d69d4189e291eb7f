using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Geodesics as Hamilton's equations for H = ½ g^μν p_μ p_ν (<see cref="RayState4.K"/> holds the covariant
/// p_μ): dx^μ/dλ = ∂H/∂p_μ = g^μν p_ν, dp_μ/dλ = −∂H/∂x^μ = ½ ∂_μ g_αβ k^α k^β. Components of p along
/// Killing directions (p_t, and p_φ in spherical charts) are then constant up to rounding, whatever the step,
/// because their force is identically zero.
/// </summary>
public struct HamiltonianGeodesicSystem<TMetric> : IOdeSystem<RayState4> where TMetric : struct, IMetricField
{
    private readonly TMetric _metric;

    public HamiltonianGeodesicSystem(TMetric metric) { _metric = metric; }

    public readonly TMetric Metric => _metric;

    public readonly RayState4 Derivative(in RayState4 y)
    {
        _metric.MetricDerivatives(in y.X, out _, out Metric4 inverse, out MetricDerivative4 dg);
        Vector4d k = inverse.Apply(in y.K);
        return new RayState4(in k, GeodesicMath.HamiltonianForce(in dg, in k), 1, 0);
    }
}
