using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Receives the concrete geodesic transport chosen for a metric scene (generic visitor: one instantiation per
/// metric × integrator), with its geodesic-specific API (chart states, disk emission, frequency ratios).
/// </summary>
public interface IGeodesicTransportConsumer
{
    void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
        where TMetric : struct, IMetricField
        where TIntegrator : struct, IIntegrator<RayState4>;
}
