using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// <see cref="TransportSettings"/> in a blittable form for kernel arguments (its bool becomes an int); the kernel rebuilds
/// the CPU's own settings struct from it, so the transport reads the same values.
/// </summary>
public struct GrinSettings
{
    public IntegratorKind Integrator;
    public double Tolerance, StepLength, MinStepLength, MaxStepLength, StepAdaptGain, LowCurvatureBoost, EscapeRadius;
    public int CollisionEveryNSteps, MaxSteps, ConstraintProjection;

    public static GrinSettings Of(in TransportSettings s) => new()
    {
        Integrator = s.Integrator, Tolerance = s.Tolerance, StepLength = s.StepLength, MinStepLength = s.MinStepLength,
        MaxStepLength = s.MaxStepLength, StepAdaptGain = s.StepAdaptGain, LowCurvatureBoost = s.LowCurvatureBoost, EscapeRadius = s.EscapeRadius,
        CollisionEveryNSteps = s.CollisionEveryNSteps, MaxSteps = s.MaxSteps, ConstraintProjection = s.ConstraintProjection ? 1 : 0,
    };

    public readonly TransportSettings ToSettings() => new(Integrator, Tolerance, StepLength, MinStepLength, MaxStepLength, StepAdaptGain,
        LowCurvatureBoost, CollisionEveryNSteps, MaxSteps, EscapeRadius, ConstraintProjection != 0);
}
