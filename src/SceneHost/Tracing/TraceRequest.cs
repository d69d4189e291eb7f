using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>One ray to trace through a scene, with optional overrides of the scene's transport settings.</summary>
public sealed record TraceRequest
{
    /// <summary>Scene file; may be null when <see cref="Metric"/> is given (an empty scene in that metric).</summary>
    public required string? ScenePath { get; init; }
    public required Double3 From { get; init; }
    public required Double3 Direction { get; init; }
    public double? EscapeRadius { get; init; }
    public IntegratorKind? Integrator { get; init; }
    public double? Tolerance { get; init; }
    public double? StepLength { get; init; }
    public int? MaxSteps { get; init; }
    /// <summary>Metric type overriding (or supplying) the scene's "metric", with <see cref="Mass"/> and <see cref="Spin"/>.</summary>
    public MetricKind? Metric { get; init; }
    public double? Mass { get; init; }
    public double? Spin { get; init; }
    public ObserverKind? Observer { get; init; }
    public double? HorizonMargin { get; init; }
}
