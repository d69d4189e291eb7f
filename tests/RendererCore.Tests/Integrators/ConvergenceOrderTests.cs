using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Integrators;

/// <summary>
/// Step-halving: at fixed step h the global error behaves like C·h^p, so log2(e(h)/e(h/2)) → p.
/// Oracles are closed-form solutions (oscillator flow; Kepler orbit returning to perihelion after
/// its period 2π). RKF45 is checked at its propagated order 4 and DOPRI5 at its propagated order 5.
/// </summary>
public class ConvergenceOrderTests
{
    private readonly ITestOutputHelper _output;

    public ConvergenceOrderTests(ITestOutputHelper output) { _output = output; }

    // Step counts put every method in its asymptotic regime (observed order stable to ±0.05 across the
    // neighbouring doublings) while the smaller error stays ≥ 1e-9, far above the ~1e-14 round-off
    // floor of a few thousand steps. The ±0.1 band therefore only admits the O(h) correction to p.
    [Theory]
    [InlineData(IntegratorKind.Euler, 4000, 1)]
    [InlineData(IntegratorKind.Midpoint, 1000, 2)]
    [InlineData(IntegratorKind.Verlet, 1000, 2)]
    [InlineData(IntegratorKind.RK4, 100, 4)]
    [InlineData(IntegratorKind.RKF45, 100, 4)]
    [InlineData(IntegratorKind.DOPRI5, 80, 5)]
    public void OscillatorObservedOrderMatches(IntegratorKind kind, int steps, int expectedOrder)
    {
        var system = new HarmonicOscillator(1.0);
        var y0 = new PhaseState(1.0, 0.0, 0.0, 0.5);
        const double duration = 10.0;
        PhaseState exact = system.Exact(y0, duration);
        double coarse = FixedStep.Integrate(kind, system, y0, duration, steps).DistanceTo(exact);
        double fine = FixedStep.Integrate(kind, system, y0, duration, 2 * steps).DistanceTo(exact);
        double observed = Math.Log2(coarse / fine);
        _output.WriteLine($"{kind}: e(h)={coarse:E3} e(h/2)={fine:E3} observed order {observed:F4}");
        Assert.True(fine > 1e-12, "error fell to round-off level; the ratio would be meaningless");
        Assert.InRange(observed, expectedOrder - 0.1, expectedOrder + 0.1);
    }

    // Kepler e = 0.5 is nonlinear with a 9x speed contrast between perihelion and aphelion, so the
    // h^(p+1) terms are larger: the band is widened to ±0.3 (observed orders at these n lie within 0.2).
    // RKF45 is left out here: its fourth-order error constant is so small on this orbit that the h^5
    // term still dominates when the error reaches round-off (observed 4.7 → 4.3 → round-off); its local
    // order on Kepler is checked instead by the error-estimate test in RungeKuttaFehlberg45Tests.
    [Theory]
    [InlineData(IntegratorKind.Midpoint, 1600, 2)]
    [InlineData(IntegratorKind.Verlet, 400, 2)]
    [InlineData(IntegratorKind.RK4, 800, 4)]
    [InlineData(IntegratorKind.DOPRI5, 400, 5)]
    public void KeplerOrbitObservedOrderMatches(IntegratorKind kind, int steps, int expectedOrder)
    {
        var system = new KeplerProblem(0.5);
        PhaseState start = system.Start;
        const double period = 2.0 * Math.PI;
        double coarse = FixedStep.Integrate(kind, system, start, period, steps).DistanceTo(start);
        double fine = FixedStep.Integrate(kind, system, start, period, 2 * steps).DistanceTo(start);
        double observed = Math.Log2(coarse / fine);
        _output.WriteLine($"{kind}: e(h)={coarse:E3} e(h/2)={fine:E3} observed order {observed:F4}");
        Assert.True(fine > 1e-11, "error fell to round-off level; the ratio would be meaningless");
        Assert.InRange(observed, expectedOrder - 0.3, expectedOrder + 0.3);
    }
}
