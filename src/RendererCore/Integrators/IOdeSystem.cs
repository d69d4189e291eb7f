namespace XPrimeRay.RendererCore.Integrators;

/// <summary>An autonomous first-order system dy/dσ = f(y). Implemented by structs (no per-step dispatch).</summary>
public interface IOdeSystem<TState> where TState : struct, IStateVector<TState>
{
    /// <summary>f(y).</summary>
    TState Derivative(in TState y);
}
