using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Integrators;

public class AdaptiveStepControllerTests
{
    private readonly ITestOutputHelper _output;

    public AdaptiveStepControllerTests(ITestOutputHelper output) { _output = output; }

    [Fact]
    public void OversizedTrialIsRejectedAndShrunkUntilAccepted()
    {
        var system = new KeplerProblem(0.9); // perihelion speed ≈ 4.4: a unit step is far too long
        PhaseState y0 = system.Start;
        const double tol = 1e-8;

        var probe = new DormandPrince5<PhaseState>();
        probe.Step(ref system, in y0, 1.0, tol, tol, out double rawError);
        Assert.True(rawError > 1.0, "premise: the trial step must violate the tolerance");

        var controller = new AdaptiveStepController(1e-9, 1.0, tol, tol);
        var integrator = new DormandPrince5<PhaseState>();
        PhaseState y1 = controller.Advance(ref integrator, ref system, in y0, 1.0, out AdaptiveStepReport report);
        _output.WriteLine($"rejections {report.Rejections}, step {report.StepTaken:E3}, err {report.ErrorNorm:F3}, next {report.NextStep:E3}");

        Assert.True(report.Rejections >= 1);
        Assert.Equal(report.Rejections, controller.RejectedSteps);
        Assert.Equal(1, controller.AcceptedSteps);
        Assert.False(report.ForcedMinStep);
        Assert.True(report.ErrorNorm <= 1.0);
        Assert.True(report.StepTaken < 1.0);
        // Right after a rejection the next proposal may not grow.
        Assert.True(report.NextStep <= report.StepTaken);
        // The returned state is exactly one DOPRI5 step of the reported size, and interpolation covers it.
        var check = new DormandPrince5<PhaseState>();
        Assert.Equal(check.Step(ref system, in y0, report.StepTaken, tol, tol, out double checkError), y1);
        Assert.Equal(checkError, report.ErrorNorm);
        Assert.Equal(y1, integrator.Interpolate(1.0));
    }

    [Fact]
    public void EccentricOrbitKeepsStepsWithinBoundsAndMeetsTolerance()
    {
        var system = new KeplerProblem(0.9);
        const double minStep = 1e-6, maxStep = 0.05, tol = 1e-9, period = 2 * Math.PI;
        var controller = new AdaptiveStepController(minStep, maxStep, tol, tol);
        var integrator = new DormandPrince5<PhaseState>();
        PhaseState y = system.Start;
        double t = 0.0, h = maxStep, smallest = double.MaxValue, largest = 0.0;
        while (period - t > 1e-12)
        {
            y = controller.Advance(ref integrator, ref system, in y, Math.Min(h, period - t), out AdaptiveStepReport report);
            Assert.InRange(report.StepTaken, minStep, maxStep);
            Assert.InRange(report.NextStep, minStep, maxStep);
            Assert.True(report.ErrorNorm <= 1.0 && !report.ForcedMinStep);
            smallest = Math.Min(smallest, report.StepTaken);
            largest = Math.Max(largest, report.StepTaken);
            t += report.StepTaken;
            h = report.NextStep;
        }
        double error = y.DistanceTo(system.Start);
        _output.WriteLine($"{controller.AcceptedSteps} accepted, {controller.RejectedSteps} rejected, h in [{smallest:E2}, {largest:E2}], return error {error:E3}");
        // Steps must adapt: e = 0.9 has a 361x speed contrast; the aphelion arc should hit the cap.
        Assert.Equal(maxStep, largest);
        Assert.True(smallest < maxStep / 10);
        // ~250 steps, each with local error up to tol·(1 + |y|) and |y| ≤ 4.4, sum to ≲ 1.4e-6, and Kepler's flow shears energy errors into phase errors growing over the orbit (measured: 9e-6,
        // i.e. ~1e4·tol). 1e5·tol = 1e-4 bounds that with margin; accepting even one over-long perihelion
        // step (h = 0.05 where |ṗ| ≈ 100) would give an O(1e-2) error.
        Assert.True(error < 1e5 * tol, $"return error {error:E3}");
    }

    [Fact]
    public void UnreachableToleranceEndsInFlaggedMinimumStep()
    {
        var system = new KeplerProblem(0.5);
        PhaseState y0 = system.Start;
        // 1e-30 absolute with no relative part cannot be met at h = 1e-3 (local error ~1e-16 at least).
        var controller = new AdaptiveStepController(1e-3, 1.0, 1e-30, 0.0);
        var integrator = new DormandPrince5<PhaseState>();
        controller.Advance(ref integrator, ref system, in y0, 0.5, out AdaptiveStepReport report);
        Assert.True(report.ForcedMinStep);
        Assert.Equal(1e-3, report.StepTaken);
        Assert.Equal(1e-3, report.NextStep);
        Assert.True(report.ErrorNorm > 1.0);
        Assert.InRange(report.Rejections, 1, controller.MaxRejectionsPerStep + 1);
        Assert.Equal(1, controller.ForcedMinSteps);
    }

    [Fact]
    public void RetriesAreBoundedThenMinimumStepIsTaken()
    {
        var counted = new CountingSystem<KeplerProblem>(new KeplerProblem(0.5));
        PhaseState y0 = counted.Inner.Start;
        var controller = new AdaptiveStepController(1e-12, 1.0, 1e-30, 0.0, maxRejectionsPerStep: 2);
        var integrator = new DormandPrince5<PhaseState>();
        controller.Advance(ref integrator, ref counted, in y0, 1.0, out AdaptiveStepReport report);
        // Three rejected attempts (the allowed two retries exhausted), then one step at MinStep.
        Assert.Equal(3, report.Rejections);
        Assert.Equal(1e-12, report.StepTaken);
        // Four attempts from the same start: 7 evaluations, then 6 each thanks to the reused f(y0).
        Assert.Equal(7 + 3 * 6, counted.Evaluations);
    }

    [Fact]
    public void MethodsWithoutEstimateAreAcceptedAtClampedSize()
    {
        var system = new HarmonicOscillator(1.0);
        var y0 = new PhaseState(1.0, 0.0, 0.0, 0.5);
        var controller = new AdaptiveStepController(0.01, 0.1, 1e-12, 1e-12);
        var integrator = new RungeKutta4<PhaseState>();
        controller.Advance(ref integrator, ref system, in y0, 5.0, out AdaptiveStepReport big);
        controller.Advance(ref integrator, ref system, in y0, 1e-5, out AdaptiveStepReport small);
        controller.Advance(ref integrator, ref system, in y0, double.NaN, out AdaptiveStepReport nan);
        Assert.Equal((0.1, 0.1, 0), (big.StepTaken, big.NextStep, big.Rejections));
        Assert.Equal((0.01, 0.01, 0), (small.StepTaken, small.NextStep, small.Rejections));
        Assert.Equal(0.01, nan.StepTaken);
        Assert.Equal(0, controller.RejectedSteps);
    }

    [Fact]
    public void InvalidConfigurationIsRefused()
    {
        Assert.Throws<ArgumentOutOfRangeException>(() => new AdaptiveStepController(0.0, 1.0, 1e-6, 1e-6));
        Assert.Throws<ArgumentOutOfRangeException>(() => new AdaptiveStepController(1.0, 0.5, 1e-6, 1e-6));
        Assert.Throws<ArgumentOutOfRangeException>(() => new AdaptiveStepController(1e-6, 1.0, 0.0, 0.0));
        Assert.Throws<ArgumentOutOfRangeException>(() => new AdaptiveStepController(1e-6, 1.0, 1e-6, 1e-6, minFactor: 1.5));
    }
}
