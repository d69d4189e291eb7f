using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Integrators;

public class StormerVerletTests
{
    private readonly ITestOutputHelper _output;

    public StormerVerletTests(ITestOutputHelper output) { _output = output; }

    [Fact]
    public void OscillatorEnergyStaysBoundedWhileEulerDrifts()
    {
        var system = new HarmonicOscillator(1.0);
        var y0 = new PhaseState(1.0, 0.0, 0.0, 0.5);
        double e0 = system.Energy(y0);
        const double h = 0.01;
        const int steps = 10_000;
        var verlet = new StormerVerlet<PhaseState>();
        var euler = new Euler<PhaseState>();
        PhaseState v = y0, u = y0;
        double worstVerlet = 0.0;
        for (int i = 0; i < steps; i++)
        {
            v = verlet.Step(ref system, in v, h, 1.0, 0.0, out _);
            u = euler.Step(ref system, in u, h, 1.0, 0.0, out _);
            worstVerlet = Math.Max(worstVerlet, Math.Abs(system.Energy(v) - e0) / e0);
        }
        double eulerGrowth = system.Energy(u) / e0;
        _output.WriteLine($"Verlet worst relative energy error {worstVerlet:E3}; Euler energy ratio {eulerGrowth:F6}");
        // Kick–drift–kick on this oscillator exactly conserves H̃ = |p|²/2 + (1 − h²/4)|q|²/2, so
        // |E − E0|/E0 ≤ (h²/4)/(1 − h²/4) ≈ 2.5e-5 for all time; h²/2 leaves a 2x margin and any secular
        // drift would break it long before 10⁴ steps (a drift of even 1e-8 per step would reach 1e-4).
        Assert.True(worstVerlet <= h * h / 2, $"Verlet energy error {worstVerlet:E3}");
        // Forward Euler multiplies this energy by exactly (1 + h²ω²) per step; round-off over 10⁴ steps
        // stays near 1e-12 relative.
        double expectedGrowth = Math.Pow(1 + h * h, steps);
        Assert.True(Math.Abs(eulerGrowth / expectedGrowth - 1) < 1e-10, $"Euler growth {eulerGrowth} vs {expectedGrowth}");
        Assert.True(eulerGrowth > 2.5, "Euler should have drifted by e^1 ≈ 2.7x");
    }

    [Fact]
    public void KeplerEnergyErrorDoesNotGrowOverManyOrbits()
    {
        var system = new KeplerProblem(0.5);
        const int stepsPerOrbit = 200, orbits = 50;
        double h = 2 * Math.PI / stepsPerOrbit;
        double e0 = KeplerProblem.Energy(system.Start);
        double WorstFirstAndLastOrbit<TIntegrator>(out double last) where TIntegrator : struct, IIntegrator<PhaseState>
        {
            var integrator = new TIntegrator();
            PhaseState y = system.Start;
            double first = 0.0;
            last = 0.0;
            for (int i = 0; i < stepsPerOrbit * orbits; i++)
            {
                y = integrator.Step(ref system, in y, h, 1.0, 0.0, out _);
                double error = Math.Abs(KeplerProblem.Energy(y) - e0);
                if (i < stepsPerOrbit) first = Math.Max(first, error);
                if (i >= stepsPerOrbit * (orbits - 1)) last = Math.Max(last, error);
            }
            return first;
        }
        double verletFirst = WorstFirstAndLastOrbit<StormerVerlet<PhaseState>>(out double verletLast);
        double rk4First = WorstFirstAndLastOrbit<RungeKutta4<PhaseState>>(out double rk4Last);
        _output.WriteLine($"Verlet first/last orbit {verletFirst:E3}/{verletLast:E3}; RK4 {rk4First:E3}/{rk4Last:E3}");
        // Symplectic: the energy error is quasi-periodic, the same O(h²) excursion every orbit (the orbit
        // only precesses), so orbit 50 may not exceed orbit 1 by more than 10 %.
        Assert.True(verletLast <= 1.1 * verletFirst, "Verlet energy error grew");
        // Contrast, showing the test can detect drift: RK4 is far more accurate per step but not
        // symplectic; its energy error grows linearly, so orbit 50 is ~50x orbit 1 less the first
        // orbit's oscillating part (measured ~30x). Requiring 20x makes the contrast unmistakable.
        Assert.True(rk4Last >= 20 * rk4First, "RK4 was expected to drift");
    }

    [Fact]
    public void ContinuedStepsReuseLastKickWithoutChangingResults()
    {
        var counted = new CountingSystem<KeplerProblem>(new KeplerProblem(0.5));
        var plain = new KeplerProblem(0.5);
        var reusing = new StormerVerlet<PhaseState>();
        var fresh = new StormerVerlet<PhaseState>();
        PhaseState a = plain.Start, b = plain.Start;
        const int steps = 50;
        for (int i = 0; i < steps; i++)
        {
            a = reusing.Step(ref counted, in a, 0.01, 1.0, 0.0, out _);
            fresh.Reset();
            b = fresh.Step(ref plain, in b, 0.01, 1.0, 0.0, out _);
            // Kepler's ṗ = −q/|q|³ ignores p, so the cached kick at (q1, p½) equals the fresh one at (q1, p1).
            Assert.Equal(b, a);
        }
        Assert.Equal(3 + 2 * (steps - 1), counted.Evaluations);
    }
}
