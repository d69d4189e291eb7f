using System;

namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// Standard accept/reject step-size control for embedded integrators (Hairer–Nørsett–Wanner §II.4):
/// a step is accepted when its scaled error norm is ≤ 1, and the next size is
/// h·clamp(safety·err^(−1/(order+1)), minFactor, maxFactor), never growing right after a rejection,
/// always clamped to [MinStep, MaxStep]. Steps are positive (integrate forward in the parameter).
/// Each call makes at most MaxRejectionsPerStep retries; after that, or when a rejected step is
/// already at MinStep, it returns a MinStep step and flags it in the report, so it cannot loop forever.
/// Methods without an error estimate are always accepted at the (clamped) proposed size.
/// </summary>
/// <remarks>
/// The exponent uses the integrator's propagated <see cref="IIntegrator{TState}.Order"/>. For DOPRI5
/// (order 5, embedded estimate ∝ h⁵) that gives 1/6 instead of the "textbook" 1/5, a mildly cautious
/// choice close to the 0.17 that Hairer's PI-controlled DOPRI5 uses. A mutable struct: pass by ref.
/// </remarks>
public struct AdaptiveStepController
{
    public readonly double MinStep, MaxStep, AbsTol, RelTol, Safety, MinFactor, MaxFactor;
    public readonly int MaxRejectionsPerStep;

    /// <summary>Steps returned so far (including forced ones).</summary>
    public int AcceptedSteps { get; private set; }
    /// <summary>Attempts rejected so far.</summary>
    public int RejectedSteps { get; private set; }
    /// <summary>Steps returned with <see cref="AdaptiveStepReport.ForcedMinStep"/> set.</summary>
    public int ForcedMinSteps { get; private set; }

    public AdaptiveStepController(double minStep, double maxStep, double absTol, double relTol,
        double safety = 0.9, double minFactor = 0.2, double maxFactor = 5.0, int maxRejectionsPerStep = 16)
    {
        if (!(minStep > 0.0) || !(maxStep >= minStep) || double.IsInfinity(maxStep))
            throw new ArgumentOutOfRangeException(nameof(minStep), "Need 0 < minStep ≤ maxStep < ∞.");
        if (!(absTol >= 0.0) || !(relTol >= 0.0) || absTol + relTol == 0.0)
            throw new ArgumentOutOfRangeException(nameof(absTol), "Tolerances must be ≥ 0 and not both zero.");
        if (!(safety > 0.0 && safety <= 1.0) || !(minFactor > 0.0 && minFactor < 1.0) || !(maxFactor > 1.0))
            throw new ArgumentOutOfRangeException(nameof(safety), "Need 0 < safety ≤ 1, 0 < minFactor < 1 < maxFactor.");
        if (maxRejectionsPerStep < 0) throw new ArgumentOutOfRangeException(nameof(maxRejectionsPerStep));
        this = new AdaptiveStepController(minStep, maxStep, absTol, relTol, safety, minFactor, maxFactor, maxRejectionsPerStep, checkedAlready: true);
    }

    /// <summary>
    /// A controller with the default safety and factors for bounds and tolerances that the caller has already validated
    /// (e.g. <see cref="XPrimeRay.RendererCore.Relativity.Geodesics.GeodesicSettings"/>'s): no argument checks, so GPU kernels, which cannot throw, build it too.
    /// </summary>
    public static AdaptiveStepController Prevalidated(double minStep, double maxStep, double absTol, double relTol) =>
        new(minStep, maxStep, absTol, relTol, 0.9, 0.2, 5.0, 16, checkedAlready: true);

    private AdaptiveStepController(double minStep, double maxStep, double absTol, double relTol, double safety, double minFactor,
        double maxFactor, int maxRejectionsPerStep, bool checkedAlready)
    {
        MinStep = minStep; MaxStep = maxStep; AbsTol = absTol; RelTol = relTol;
        Safety = safety; MinFactor = minFactor; MaxFactor = maxFactor; MaxRejectionsPerStep = maxRejectionsPerStep;
        AcceptedSteps = 0; RejectedSteps = 0; ForcedMinSteps = 0;
    }

    /// <summary>
    /// Advances y by one accepted step, starting from a trial size <paramref name="proposedStep"/>
    /// (typically the previous report's <see cref="AdaptiveStepReport.NextStep"/>). After it returns,
    /// the integrator's <see cref="IIntegrator{TState}.Interpolate"/> covers the returned step.
    /// </summary>
    public TState Advance<TState, TIntegrator, TSystem>(ref TIntegrator integrator, ref TSystem system, in TState y,
        double proposedStep, out AdaptiveStepReport report)
        where TState : struct, IStateVector<TState>
        where TIntegrator : struct, IIntegrator<TState>
        where TSystem : struct, IOdeSystem<TState>
    {
        double h = ClampStep(proposedStep);
        double exponent = -1.0 / (integrator.Order + 1);
        int rejections = 0;
        while (true)
        {
            TState y1 = integrator.Step(ref system, in y, h, AbsTol, RelTol, out double err);
            if (!integrator.HasErrorEstimate)
                return Accept(in y1, new AdaptiveStepReport(h, h, 0.0, 0, false), out report);

            if (err <= 1.0)
            {
                double grow = err == 0.0 ? MaxFactor : Math.Min(MaxFactor, Math.Max(MinFactor, Safety * Math.Pow(err, exponent)));
                if (rejections > 0) grow = Math.Min(grow, 1.0);
                return Accept(in y1, new AdaptiveStepReport(h, ClampStep(h * grow), err, rejections, false), out report);
            }

            rejections++;
            RejectedSteps++;
            if (h <= MinStep || rejections > MaxRejectionsPerStep)
            {
                if (h > MinStep)
                {
                    h = MinStep;
                    y1 = integrator.Step(ref system, in y, h, AbsTol, RelTol, out err);
                }
                bool forced = !(err <= 1.0);
                if (forced) ForcedMinSteps++;
                return Accept(in y1, new AdaptiveStepReport(h, MinStep, err, rejections, forced), out report);
            }

            // NaN or huge errors give a NaN or tiny factor: shrink by the maximum allowed amount.
            double shrink = Safety * Math.Pow(err, exponent);
            if (!(shrink >= MinFactor)) shrink = MinFactor;
            h = Math.Max(h * Math.Min(shrink, 1.0), MinStep);
        }
    }

    private TState Accept<TState>(in TState y1, in AdaptiveStepReport made, out AdaptiveStepReport report)
    {
        AcceptedSteps++;
        report = made;
        return y1;
    }

    private readonly double ClampStep(double h) => h >= MaxStep ? MaxStep : h >= MinStep ? h : MinStep;
}
