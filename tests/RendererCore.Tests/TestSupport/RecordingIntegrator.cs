using System.Collections.Generic;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Tests.TestSupport;

/// <summary>One call of <see cref="IIntegrator{TState}.Step"/> as the transport made it.</summary>
public readonly record struct StepRecord(GrinState Start, double H, GrinState End);

/// <summary>
/// Wraps an integrator and records every step the transport asks for (rejected adaptive tries included),
/// so a test can recover the full state — momentum included — at the start of any emitted segment.
/// </summary>
public struct RecordingIntegrator<TInner> : IIntegrator<GrinState> where TInner : struct, IIntegrator<GrinState>
{
    private TInner _inner;
    public readonly List<StepRecord> Steps;

    public RecordingIntegrator(List<StepRecord> steps) { _inner = default; Steps = steps; }

    public readonly IntegratorKind Kind => _inner.Kind;
    public readonly int Order => _inner.Order;
    public readonly bool HasErrorEstimate => _inner.HasErrorEstimate;
    public readonly bool HasDenseOutput => _inner.HasDenseOutput;

    public GrinState Step<TSystem>(ref TSystem system, in GrinState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<GrinState>
    {
        GrinState next = _inner.Step(ref system, in y, h, absTol, relTol, out errorNorm);
        Steps.Add(new StepRecord(y, h, next));
        return next;
    }

    public readonly GrinState Interpolate(double theta) => _inner.Interpolate(theta);

    public void Reset() => _inner.Reset();
}
