using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Integrators;

public class RungeKuttaFehlberg45Tests
{
    private readonly ITestOutputHelper _output;

    public RungeKuttaFehlberg45Tests(ITestOutputHelper output) { _output = output; }

    [Fact]
    public void ErrorEstimateMatchesTrueErrorOfPropagatedFourthOrderSolution()
    {
        var system = new KeplerProblem(0.5);
        const double t0 = 1.0;
        PhaseState y0 = system.Exact(t0);
        foreach (double h in new[] { 0.04, 0.02 })
        {
            var integrator = new RungeKuttaFehlberg45<PhaseState>();
            PhaseState y1 = integrator.Step(ref system, in y0, h, 1.0, 0.0, out double estimate);
            double trueError = y1.DistanceTo(system.Exact(t0 + h));
            _output.WriteLine($"h={h}: estimate {estimate:E3}, true local error {trueError:E3}");
            // estimate = |y5 − y4| = |err(y4) − err(y5)| = err(y4)·(1 + O(h)) since y4 is what is returned;
            // at these h the O(h) term is ≲ 20 %. A method propagating y5 would give a ratio ≫ 1 instead.
            Assert.InRange(estimate / trueError, 0.8, 1.25);
        }
    }

    [Fact]
    public void RetryFromSameStartReusesFirstStage()
    {
        var counted = new CountingSystem<KeplerProblem>(new KeplerProblem(0.5));
        var integrator = new RungeKuttaFehlberg45<PhaseState>();
        PhaseState y0 = counted.Inner.Start;
        integrator.Step(ref counted, in y0, 0.5, 1e-8, 1e-8, out _);
        PhaseState retried = integrator.Step(ref counted, in y0, 0.1, 1e-8, 1e-8, out _);
        Assert.Equal(6 + 5, counted.Evaluations);
        var plain = new KeplerProblem(0.5);
        var fresh = new RungeKuttaFehlberg45<PhaseState>();
        Assert.Equal(fresh.Step(ref plain, in y0, 0.1, 1e-8, 1e-8, out _), retried);
    }
}
