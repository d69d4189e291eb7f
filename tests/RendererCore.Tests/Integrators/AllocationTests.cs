using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>The hot path must not touch the GC heap: every integrator and the controller, 10⁴ steps.</summary>
public class AllocationTests
{
    private const int Steps = 10_000;

    [Theory]
    [InlineData(IntegratorKind.Euler)]
    [InlineData(IntegratorKind.Midpoint)]
    [InlineData(IntegratorKind.RK4)]
    [InlineData(IntegratorKind.RKF45)]
    [InlineData(IntegratorKind.DOPRI5)]
    [InlineData(IntegratorKind.Verlet)]
    public void FixedStepsAllocateNothing(IntegratorKind kind)
    {
        long allocated = kind switch
        {
            IntegratorKind.Euler => MeasureFixed<Euler<PhaseState>>(),
            IntegratorKind.Midpoint => MeasureFixed<Midpoint<PhaseState>>(),
            IntegratorKind.RK4 => MeasureFixed<RungeKutta4<PhaseState>>(),
            IntegratorKind.RKF45 => MeasureFixed<RungeKuttaFehlberg45<PhaseState>>(),
            IntegratorKind.DOPRI5 => MeasureFixed<DormandPrince5<PhaseState>>(),
            _ => MeasureFixed<StormerVerlet<PhaseState>>(),
        };
        Assert.Equal(0, allocated);
    }

    [Fact]
    public void AdaptiveStepsWithInterpolationAllocateNothing()
    {
        var system = new KeplerProblem(0.7);
        var integrator = new DormandPrince5<PhaseState>();
        var controller = new AdaptiveStepController(1e-9, 0.1, 1e-9, 1e-9);
        PhaseState y = system.Start;
        double h = 0.1, sink = 0.0;
        for (int i = 0; i < 100; i++) Advance(ref controller, ref integrator, ref system, ref y, ref h, ref sink); // warm-up / JIT
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int i = 0; i < Steps; i++) Advance(ref controller, ref integrator, ref system, ref y, ref h, ref sink);
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.Equal(0, allocated);
        Assert.True(double.IsFinite(sink)); // keeps the loop observable
    }

    private static void Advance(ref AdaptiveStepController controller, ref DormandPrince5<PhaseState> integrator,
        ref KeplerProblem system, ref PhaseState y, ref double h, ref double sink)
    {
        y = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
        h = report.NextStep;
        sink += integrator.Interpolate(0.5).Qx;
    }

    private static long MeasureFixed<TIntegrator>() where TIntegrator : struct, IIntegrator<PhaseState>
    {
        var system = new HarmonicOscillator(1.0);
        var integrator = new TIntegrator();
        var y = new PhaseState(1.0, 0.0, 0.0, 0.5);
        for (int i = 0; i < 100; i++) y = integrator.Step(ref system, in y, 1e-3, 1e-6, 1e-6, out _); // warm-up / JIT
        double sink = 0.0;
        long before = GC.GetAllocatedBytesForCurrentThread();
        for (int i = 0; i < Steps; i++)
        {
            y = integrator.Step(ref system, in y, 1e-3, 1e-6, 1e-6, out double error);
            sink += integrator.Interpolate(0.5).Qx + error;
        }
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        Assert.True(double.IsFinite(sink)); // keeps the loop observable
        return allocated;
    }
}
