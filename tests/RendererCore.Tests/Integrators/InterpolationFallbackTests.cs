using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Integrators;

public class InterpolationFallbackTests
{
    [Theory]
    [InlineData(IntegratorKind.Euler)]
    [InlineData(IntegratorKind.Midpoint)]
    [InlineData(IntegratorKind.RK4)]
    [InlineData(IntegratorKind.RKF45)]
    [InlineData(IntegratorKind.DOPRI5)]
    [InlineData(IntegratorKind.Verlet)]
    public void EndpointsAreExactAndDefaultBeforeFirstStep(IntegratorKind kind)
    {
        switch (kind)
        {
            case IntegratorKind.Euler: CheckEndpoints<Euler<PhaseState>>(kind); break;
            case IntegratorKind.Midpoint: CheckEndpoints<Midpoint<PhaseState>>(kind); break;
            case IntegratorKind.RK4: CheckEndpoints<RungeKutta4<PhaseState>>(kind); break;
            case IntegratorKind.RKF45: CheckEndpoints<RungeKuttaFehlberg45<PhaseState>>(kind); break;
            case IntegratorKind.DOPRI5: CheckEndpoints<DormandPrince5<PhaseState>>(kind); break;
            case IntegratorKind.Verlet: CheckEndpoints<StormerVerlet<PhaseState>>(kind); break;
        }
    }

    private static void CheckEndpoints<TIntegrator>(IntegratorKind kind) where TIntegrator : struct, IIntegrator<PhaseState>
    {
        var system = new KeplerProblem(0.5);
        var integrator = new TIntegrator();
        Assert.Equal(kind, integrator.Kind);
        Assert.Equal(default, integrator.Interpolate(0.5));
        PhaseState y0 = system.Start;
        PhaseState y1 = integrator.Step(ref system, in y0, 0.1, 1e-6, 1e-6, out _);
        // Segment chains are built from step endpoints, so these must match bit for bit.
        Assert.Equal(y0, integrator.Interpolate(0.0));
        Assert.Equal(y1, integrator.Interpolate(1.0));
        integrator.Reset();
        Assert.Equal(default, integrator.Interpolate(0.5));
    }

    [Fact]
    public void StartSlopeQuadraticOfRk4HasThirdOrderLocalError()
    {
        var system = new KeplerProblem(0.5);
        const double t0 = 1.0;
        PhaseState y0 = system.Exact(t0);
        double MidpointError(double h)
        {
            var integrator = new RungeKutta4<PhaseState>();
            integrator.Step(ref system, in y0, h, 1.0, 0.0, out _);
            return integrator.Interpolate(0.5).DistanceTo(system.Exact(t0 + 0.5 * h));
        }
        // The quadratic matches y0, f(y0) and y1 (itself O(h⁵) accurate), so its error is the cubic
        // Taylor term, O(h³): halving h divides it by ~8. ±0.3 admits the O(h) correction.
        double order = Math.Log2(MidpointError(0.04) / MidpointError(0.02));
        Assert.InRange(order, 2.7, 3.3);
    }
}
