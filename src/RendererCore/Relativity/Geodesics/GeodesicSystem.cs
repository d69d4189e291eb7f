using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// The geodesic equation as a first-order system in the affine parameter λ: dx^μ/dλ = k^μ,
/// dk^μ/dλ = −Γ^μ_αβ k^α k^β, dλ/dλ = 1 (<see cref="RayState4.K"/> holds the contravariant k^μ).
/// </summary>
public struct GeodesicSystem<TMetric> : IOdeSystem<RayState4> where TMetric : struct, IMetricField
{
    private readonly TMetric _metric;

    public GeodesicSystem(TMetric metric) { _metric = metric; }

    public readonly TMetric Metric => _metric;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public readonly RayState4 Derivative(in RayState4 y) =>
        new(in y.K, _metric.GeodesicAcceleration(in y.X, in y.K), 1, 0);
}
