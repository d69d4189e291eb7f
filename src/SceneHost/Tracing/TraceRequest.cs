using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>One ray to trace through a scene, with optional overrides of the scene's transport settings.</summary>
public sealed record TraceRequest
{
    public required string ScenePath { get; init; }
    public required Double3 From { get; init; }
    public required Double3 Direction { get; init; }
    public double? EscapeRadius { get; init; }
    public IntegratorKind? Integrator { get; init; }
    public double? Tolerance { get; init; }
    public double? StepLength { get; init; }
    public int? MaxSteps { get; init; }
}
