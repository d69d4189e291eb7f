using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>Fixed-step drivers shared by the integrator tests.</summary>
public static class FixedStep
{
    /// <summary>n steps of size duration/n from y0, with a fresh integrator.</summary>
    public static PhaseState Integrate<TIntegrator, TSystem>(TSystem system, in PhaseState y0, double duration, int n)
        where TIntegrator : struct, IIntegrator<PhaseState>
        where TSystem : struct, IOdeSystem<PhaseState>
    {
        var integrator = new TIntegrator();
        double h = duration / n;
        PhaseState y = y0;
        for (int i = 0; i < n; i++) y = integrator.Step(ref system, in y, h, 1.0, 0.0, out _);
        return y;
    }

    /// <summary>Same as <see cref="Integrate{TIntegrator, TSystem}"/> with the integrator chosen by kind.</summary>
    public static PhaseState Integrate<TSystem>(IntegratorKind kind, TSystem system, in PhaseState y0, double duration, int n)
        where TSystem : struct, IOdeSystem<PhaseState> => kind switch
        {
            IntegratorKind.Euler => Integrate<Euler<PhaseState>, TSystem>(system, y0, duration, n),
            IntegratorKind.Midpoint => Integrate<Midpoint<PhaseState>, TSystem>(system, y0, duration, n),
            IntegratorKind.RK4 => Integrate<RungeKutta4<PhaseState>, TSystem>(system, y0, duration, n),
            IntegratorKind.RKF45 => Integrate<RungeKuttaFehlberg45<PhaseState>, TSystem>(system, y0, duration, n),
            IntegratorKind.DOPRI5 => Integrate<DormandPrince5<PhaseState>, TSystem>(system, y0, duration, n),
            IntegratorKind.Verlet => Integrate<StormerVerlet<PhaseState>, TSystem>(system, y0, duration, n),
            _ => throw new System.ArgumentOutOfRangeException(nameof(kind)),
        };
}
