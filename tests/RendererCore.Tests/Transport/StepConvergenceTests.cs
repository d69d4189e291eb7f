using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Transport;

/// <summary>
/// Observed convergence order of the transport with each integrator, against the fish-eye's closed-form circle
/// (an exact reference, so no reference-solution error enters the ratios).
/// </summary>
public class StepConvergenceTests
{
    private readonly ITestOutputHelper _out;
    public StepConvergenceTests(ITestOutputHelper output) { _out = output; }

    private static readonly Double3 Start = MaxwellFishEyeTests.LensCenter + new Double3(-0.3, 0.4, 0.2);
    private static readonly Double3 Direction = new Double3(0.3, 0.2, 1).Normalized();
    private const double ArcLength = 3;

    /// <summary>
    /// |x(s) − circle(s)| after ArcLength/h fixed steps, at the arc length s the transport itself reports (its s is
    /// integrated with the same order, so comparing there does not change the order).
    /// </summary>
    private static double FinalError(SceneSnapshot lens, IntegratorKind kind, double h, double tolerance = 1e-10)
    {
        bool adaptive = kind is IntegratorKind.DOPRI5 or IntegratorKind.RKF45;
        // Fixed steps: exactly ArcLength/h of them. Gain 0 / boost 1 make h the nominal arc length of every step;
        // the clamps are opened so they never act. Adaptive: the sink stops the ray at the first step past ArcLength.
        int steps = adaptive ? 1_000_000 : (int)Math.Round(ArcLength / h);
        var settings = TransportHarness.Settings(kind, h, tolerance: tolerance, collisionEvery: adaptive ? 1 : 64, maxSteps: steps);
        var (result, _) = TransportHarness.Trace(lens, settings, Start, Direction, stopAfterLength: adaptive ? ArcLength : double.PositiveInfinity);
        Assert.Equal(adaptive ? TerminationCode.Stopped : TerminationCode.MaxSteps, result.Termination);
        var circle = new FishEyeCircle(MaxwellFishEyeTests.LensCenter, MaxwellFishEyeTests.R, Start, Direction);
        return (result.Final.Position - circle.Position(result.Final.PathLength)).Length();
    }

    [Theory]
    // Base steps are chosen so the finest error stays far above rounding (≥ 1e-10) and the coarsest is in the
    // asymptotic range. Accepted band ±0.35 around the theoretical order: the ratio of two errors at halved
    // steps deviates from 2^p by the next error term, O(h) relative, i.e. a few per cent at these steps.
    [InlineData(IntegratorKind.Euler, 1, 0.004)]
    [InlineData(IntegratorKind.Midpoint, 2, 0.02)]
    [InlineData(IntegratorKind.Verlet, 2, 0.02)]
    [InlineData(IntegratorKind.RK4, 4, 0.05)]
    public void FixedStepOrderMatchesTheory(IntegratorKind kind, int order, double h0)
    {
        SceneSnapshot lens = MaxwellFishEyeTests.Lens();
        double e1 = FinalError(lens, kind, h0), e2 = FinalError(lens, kind, h0 / 2), e3 = FinalError(lens, kind, h0 / 4);
        double p1 = Math.Log2(e1 / e2), p2 = Math.Log2(e2 / e3);
        _out.WriteLine($"{kind}: errors {e1:E3} {e2:E3} {e3:E3}, observed orders {p1:F3} {p2:F3}");
        Assert.InRange(p1, order - 0.35, order + 0.35);
        Assert.InRange(p2, order - 0.35, order + 0.35);
    }

    [Fact]
    public void AdaptiveErrorFollowsTolerance()
    {
        SceneSnapshot lens = MaxwellFishEyeTests.Lens();
        foreach (IntegratorKind kind in new[] { IntegratorKind.DOPRI5, IntegratorKind.RKF45 })
        {
            double loose = FinalError(lens, kind, 0.05, 1e-6), tight = FinalError(lens, kind, 0.05, 1e-9);
            _out.WriteLine($"{kind}: error {loose:E3} at tol 1e-6, {tight:E3} at tol 1e-9");
            // Tolerance proportionality: local error ∝ tol, so a 1000× tighter tolerance must cut the global error
            // by well over 100× (we ask 100×; measured much more), and the loose error must itself be small.
            Assert.True(loose <= 1e-4, $"{kind}: error at tol 1e-6 is {loose:E3}");
            Assert.True(tight * 100 <= loose, $"{kind}: error did not follow the tolerance ({loose:E3} → {tight:E3})");
        }
    }
}
