namespace XPrimeRay.RendererCore.Integrators;

/// <summary>
/// One-step ODE integrator over a struct state. Implementations are mutable structs (they cache the
/// stages of the most recent step for FSAL reuse and dense output), so pass them by <c>ref</c> and use
/// them through a generic parameter <c>where TIntegrator : struct, IIntegrator&lt;TState&gt;</c>: the
/// JIT (and ILGPU) then specialises every call, with no boxing, virtual dispatch or allocation.
/// </summary>
/// <remarks>
/// Cached derivatives are reused only when the next <see cref="Step{TSystem}"/> starts from exactly
/// the same state (compared component-wise through <see cref="IStateVector{TSelf}.ErrorNorm"/>), so
/// the system's <see cref="IOdeSystem{TState}.Derivative"/> must be a pure function of the state.
/// Call <see cref="Reset"/> if the system itself changes while the state does not.
/// </remarks>
public interface IIntegrator<TState> where TState : struct, IStateVector<TState>
{
    /// <summary>Which method this is.</summary>
    IntegratorKind Kind { get; }

    /// <summary>Order of the propagated solution (global error ∝ h^Order at fixed step).</summary>
    int Order { get; }

    /// <summary>True when <see cref="Step{TSystem}"/> returns a meaningful embedded error estimate.</summary>
    bool HasErrorEstimate { get; }

    /// <summary>
    /// True when <see cref="Interpolate"/> is a continuous extension of the method's own order class
    /// (DOPRI5 only); false when it is a low-order fallback (documented per implementation).
    /// </summary>
    bool HasDenseOutput { get; }

    /// <summary>
    /// Advances y by one step of size h. <paramref name="errorNorm"/> is the scaled local error estimate
    /// (≤ 1 means the step meets absTol/relTol; always 0 when <see cref="HasErrorEstimate"/> is false).
    /// The integrator remembers this step for <see cref="Interpolate"/> whether or not the caller accepts it;
    /// a rejected step is simply superseded by the retry.
    /// </summary>
    TState Step<TSystem>(ref TSystem system, in TState y, double h, double absTol, double relTol, out double errorNorm)
        where TSystem : struct, IOdeSystem<TState>;

    /// <summary>
    /// State at fraction theta ∈ [0, 1] of the most recent step (theta = 0 and 1 return its exact
    /// endpoints). Returns default before the first step.
    /// </summary>
    TState Interpolate(double theta);

    /// <summary>Forgets the cached step (FSAL stages and dense-output data).</summary>
    void Reset();
}
