namespace XPrimeRay.RendererCore.Integrators;

/// <summary>What one <see cref="AdaptiveStepController.Advance{TState, TIntegrator, TSystem}"/> call did.</summary>
public readonly struct AdaptiveStepReport
{
    /// <summary>Size of the step that produced the returned state.</summary>
    public readonly double StepTaken;
    /// <summary>Proposed size for the next step, within [MinStep, MaxStep].</summary>
    public readonly double NextStep;
    /// <summary>Scaled error estimate of the returned step (0 for methods without an estimate).</summary>
    public readonly double ErrorNorm;
    /// <summary>Attempts rejected before the returned step.</summary>
    public readonly int Rejections;
    /// <summary>
    /// True when the returned step was taken at MinStep without meeting the tolerance (retries ran
    /// out or the step could not shrink further). The state is still the integrator's best effort.
    /// </summary>
    public readonly bool ForcedMinStep;

    public AdaptiveStepReport(double stepTaken, double nextStep, double errorNorm, int rejections, bool forcedMinStep)
    {
        StepTaken = stepTaken; NextStep = nextStep; ErrorNorm = errorNorm; Rejections = rejections; ForcedMinStep = forcedMinStep;
    }
}
