using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>Per-frame Tier-0 transport parameters, flattened from <see cref="RenderSettingsDesc"/> for the hot loop.</summary>
public readonly struct TransportSettings
{
    public readonly IntegratorKind Integrator;
    public readonly double Tolerance;
    public readonly double StepLength, MinStepLength, MaxStepLength, StepAdaptGain, LowCurvatureBoost;
    public readonly int CollisionEveryNSteps;
    public readonly int MaxSteps;
    public readonly double EscapeRadius;
    /// <summary>Project p back onto |p| = n after each step.</summary>
    public readonly bool ConstraintProjection;

    public TransportSettings(IntegratorKind integrator, double tolerance, double stepLength, double minStepLength,
        double maxStepLength, double stepAdaptGain, double lowCurvatureBoost, int collisionEveryNSteps, int maxSteps,
        double escapeRadius, bool constraintProjection = false)
    {
        Integrator = integrator; Tolerance = tolerance; StepLength = stepLength; MinStepLength = minStepLength;
        MaxStepLength = maxStepLength; StepAdaptGain = stepAdaptGain; LowCurvatureBoost = lowCurvatureBoost;
        CollisionEveryNSteps = collisionEveryNSteps; MaxSteps = maxSteps; EscapeRadius = escapeRadius;
        ConstraintProjection = constraintProjection;
    }

    public static TransportSettings From(RenderSettingsDesc r) => new(r.Integrator, r.Tolerance, r.StepLength,
        r.MinStepLength, r.MaxStepLength, r.StepAdaptGain, r.LowCurvatureBoost, r.CollisionEveryNSteps, r.MaxSteps,
        r.EscapeRadius, r.ConstraintProjection);

    /// <summary>A copy with another integrator, tolerance and step length (CLI overrides, tests).</summary>
    public TransportSettings With(IntegratorKind integrator, double tolerance, double stepLength) => new(integrator,
        tolerance, stepLength, MinStepLength, MaxStepLength, StepAdaptGain, LowCurvatureBoost, CollisionEveryNSteps,
        MaxSteps, EscapeRadius, ConstraintProjection);
}
