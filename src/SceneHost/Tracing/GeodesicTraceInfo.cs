using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// What a traced geodesic adds to a Tier-0 trace: the chart and side it ended in, final chart coordinates,
/// first integrals at launch and at the end (E, L_z, b = L_z/E, Carter Q — NaN outside Kerr), the largest
/// scale-free null violation |g(k,k)|/(k^t)², disk emission and frequency ratios, and the metric settings used.
/// </summary>
public sealed record GeodesicTraceInfo(
    string Metric,
    MetricChart Chart,
    int Side,
    Vector4d FinalCoordinates,
    Vector4d FinalMomentum,
    FirstIntegrals Initial,
    FirstIntegrals Final,
    double MaxNullViolation,
    bool HitDisk,
    double DiskRadius,
    double DiskFrequencyRatio,
    double InfinityFrequencyRatio,
    ObserverKind Observer)
{
    /// <summary>The metric as traced (type, parameters, observer, step settings, disk), for the report.</summary>
    public RendererCore.Scene.MetricDesc? Settings { get; init; }
}
