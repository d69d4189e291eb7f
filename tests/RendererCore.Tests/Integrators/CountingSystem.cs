using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>Wraps a system and counts derivative evaluations (the integrators take the system by ref).</summary>
public struct CountingSystem<TSystem> : IOdeSystem<PhaseState> where TSystem : struct, IOdeSystem<PhaseState>
{
    public TSystem Inner;
    public int Evaluations;

    public CountingSystem(TSystem inner) { Inner = inner; Evaluations = 0; }

    public PhaseState Derivative(in PhaseState y)
    {
        Evaluations++;
        return Inner.Derivative(in y);
    }
}
