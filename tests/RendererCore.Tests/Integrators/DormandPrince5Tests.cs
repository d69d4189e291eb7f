using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Integrators;

public class DormandPrince5Tests
{
    private readonly ITestOutputHelper _output;

    public DormandPrince5Tests(ITestOutputHelper output) { _output = output; }

    private static PhaseState IntegrateAdaptive<TSystem>(TSystem system, in PhaseState y0, double duration, double tol,
        out int steps) where TSystem : struct, IOdeSystem<PhaseState>
    {
        var integrator = new DormandPrince5<PhaseState>();
        var controller = new AdaptiveStepController(1e-12, 1.0, tol, tol);
        PhaseState y = y0;
        double t = 0.0, h = 0.01;
        steps = 0;
        while (duration - t > 1e-12 * duration)
        {
            y = controller.Advance(ref integrator, ref system, in y, Math.Min(h, duration - t), out AdaptiveStepReport report);
            t += report.StepTaken;
            h = report.NextStep;
            steps++;
        }
        return y;
    }

    [Fact]
    public void AdaptiveGlobalErrorScalesWithTolerance()
    {
        var system = new HarmonicOscillator(1.0);
        var y0 = new PhaseState(1.0, 0.0, 0.0, 0.5);
        const double duration = 20.0;
        PhaseState exact = system.Exact(y0, duration);
        double loose = IntegrateAdaptive(system, y0, duration, 1e-6, out int looseSteps).DistanceTo(exact);
        double tight = IntegrateAdaptive(system, y0, duration, 1e-9, out int tightSteps).DistanceTo(exact);
        _output.WriteLine($"tol 1e-6: err {loose:E3} in {looseSteps} steps; tol 1e-9: err {tight:E3} in {tightSteps} steps");
        // Local error per unit time is held near tol, so the global error is bounded by ~tol·T times a
        // modest growth factor (the oscillator's flow does not amplify errors): 100·tol·T is generous.
        Assert.True(loose <= 100 * 1e-6 * duration, $"loose error {loose:E3}");
        Assert.True(tight <= 100 * 1e-9 * duration, $"tight error {tight:E3}");
        // Tolerance proportionality (5th-order propagation): 1000x smaller tol ⇒ ~1000x smaller error; ≥100x required.
        Assert.True(loose / tight >= 100, $"ratio {loose / tight:F1}");
        // Step count ∝ tol^(-1/5): 1000^(1/5) ≈ 4x more steps, so the tighter run really took smaller steps.
        Assert.InRange((double)tightSteps / looseSteps, 2.5, 6.5);
    }

    [Fact]
    public void DenseOutputAtMidpointIsFifthOrderLocally()
    {
        var system = new KeplerProblem(0.5);
        const double t0 = 1.0;
        PhaseState y0 = system.Exact(t0);
        double[] errors = new double[3];
        double[] steps = { 0.2, 0.1, 0.05 };
        for (int i = 0; i < steps.Length; i++)
        {
            var integrator = new DormandPrince5<PhaseState>();
            integrator.Step(ref system, in y0, steps[i], 1.0, 0.0, out _);
            errors[i] = integrator.Interpolate(0.5).DistanceTo(system.Exact(t0 + 0.5 * steps[i]));
        }
        double order1 = Math.Log2(errors[0] / errors[1]), order2 = Math.Log2(errors[1] / errors[2]);
        _output.WriteLine($"midpoint errors {errors[0]:E3} {errors[1]:E3} {errors[2]:E3}; orders {order1:F3} {order2:F3}");
        // A fourth-order continuous extension started from the exact state has local error C·h⁵, so halving
        // h divides the midpoint error by ~32 (order 5); ±0.5 admits the O(h) correction at these h.
        Assert.InRange(order2, 4.5, 5.5);
        Assert.InRange(order1, 4.5, 5.5);
    }

    [Fact]
    public void DenseOutputAlongAdaptiveRunStaysAtToleranceLevel()
    {
        var system = new HarmonicOscillator(1.0);
        var y0 = new PhaseState(1.0, 0.0, 0.0, 0.5);
        var integrator = new DormandPrince5<PhaseState>();
        var controller = new AdaptiveStepController(1e-12, 1.0, 1e-8, 1e-8);
        PhaseState y = y0;
        double t = 0.0, h = 0.01, worstEndpoint = 0.0, worstInterior = 0.0;
        while (t < 10.0)
        {
            y = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
            foreach (double theta in new[] { 0.25, 0.5, 0.75 })
            {
                double error = integrator.Interpolate(theta).DistanceTo(system.Exact(y0, t + theta * report.StepTaken));
                worstInterior = Math.Max(worstInterior, error);
            }
            t += report.StepTaken;
            h = report.NextStep;
            worstEndpoint = Math.Max(worstEndpoint, y.DistanceTo(system.Exact(y0, t)));
        }
        _output.WriteLine($"worst endpoint error {worstEndpoint:E3}, worst interior error {worstInterior:E3}");
        // Interior points carry the global error of the step start plus the interpolant's own O(h⁵)
        // error, which is of the same order as the controlled local error (~tol); a 10x allowance over
        // the endpoint error would still catch a wrong coefficient (that would give O(h²) ~ 1e-3 errors).
        Assert.True(worstInterior <= 10 * worstEndpoint + 1e-8, $"interior {worstInterior:E3}");
    }

    [Fact]
    public void ErrorEstimateIsFifthPowerAndBoundsPropagatedError()
    {
        var system = new KeplerProblem(0.5);
        const double t0 = 1.0;
        PhaseState y0 = system.Exact(t0);
        double Estimate(double h, out double trueError)
        {
            var integrator = new DormandPrince5<PhaseState>();
            PhaseState y1 = integrator.Step(ref system, in y0, h, 1.0, 0.0, out double estimate);
            trueError = y1.DistanceTo(system.Exact(t0 + h));
            return estimate;
        }
        double coarse = Estimate(0.1, out double coarseTrue), fine = Estimate(0.05, out double fineTrue);
        _output.WriteLine($"estimates {coarse:E3} {fine:E3}, true errors {coarseTrue:E3} {fineTrue:E3}");
        // With absTol = 1, relTol = 0 the norm is the max-norm of y5 − y4 ≈ local error of y4 = O(h⁵).
        Assert.InRange(Math.Log2(coarse / fine), 4.5, 5.5);
        // The propagated fifth-order solution is an order more accurate than the estimate describes.
        Assert.True(fineTrue < fine, "estimate should exceed the true error of the propagated solution");
    }

    [Fact]
    public void FsalReusesLastStageWithoutChangingResults()
    {
        var counted = new CountingSystem<KeplerProblem>(new KeplerProblem(0.5));
        var plain = new KeplerProblem(0.5);
        var reusing = new DormandPrince5<PhaseState>();
        var fresh = new DormandPrince5<PhaseState>();
        PhaseState a = plain.Start, b = plain.Start;
        const int steps = 50;
        for (int i = 0; i < steps; i++)
        {
            a = reusing.Step(ref counted, in a, 0.05, 1e-8, 1e-8, out _);
            fresh.Reset();
            b = fresh.Step(ref plain, in b, 0.05, 1e-8, 1e-8, out _);
            Assert.Equal(b, a); // f(y1) recomputed from the same y1 is bitwise the cached last stage
        }
        // Seven stages on the first step, six afterwards.
        Assert.Equal(7 + 6 * (steps - 1), counted.Evaluations);
    }

    [Fact]
    public void RetryFromSameStartReusesFirstStage()
    {
        var counted = new CountingSystem<KeplerProblem>(new KeplerProblem(0.5));
        var integrator = new DormandPrince5<PhaseState>();
        PhaseState y0 = counted.Inner.Start;
        integrator.Step(ref counted, in y0, 0.5, 1e-8, 1e-8, out _);
        PhaseState retried = integrator.Step(ref counted, in y0, 0.1, 1e-8, 1e-8, out double retriedError);
        Assert.Equal(7 + 6, counted.Evaluations);
        var plain = new KeplerProblem(0.5);
        var fresh = new DormandPrince5<PhaseState>();
        Assert.Equal(fresh.Step(ref plain, in y0, 0.1, 1e-8, 1e-8, out double freshError), retried);
        Assert.Equal(freshError, retriedError);
    }
}
