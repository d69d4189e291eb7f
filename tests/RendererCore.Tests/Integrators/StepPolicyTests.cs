using System;
using XPrimeRay.RendererCore.Integrators;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Integrators;

public class StepPolicyTests
{
    [Fact]
    public void StraightRaysGetBoostedNominalStepWithinBounds()
    {
        Assert.Equal(0.4, StepPolicy.ComputeStep(0.1, 0.001, 1.0, 2.0, 4.0, 0.0), 15);
        Assert.Equal(0.25, StepPolicy.ComputeStep(0.1, 0.001, 0.25, 2.0, 4.0, 0.0));
        // κL = 5e-5 is below the 1e-4 threshold, so the (1 + gκL) ≈ 1.0001 reduction is still boosted.
        Assert.Equal(0.4 / (1 + 2.0 * 5e-4 * 0.1), StepPolicy.ComputeStep(0.1, 0.001, 1.0, 2.0, 4.0, 5e-4), 15);
        // κL = 2e-4: bending no longer negligible, no boost.
        Assert.Equal(0.1 / (1 + 2.0 * 2e-3 * 0.1), StepPolicy.ComputeStep(0.1, 0.001, 1.0, 2.0, 4.0, 2e-3), 15);
    }

    [Fact]
    public void TurningAnglePerStepStaysBelowInverseGain()
    {
        // The point of the heuristic: κ·h = κL/(1 + gκL) < 1/g for every κ, so no step turns the ray by
        // more than 1/g radians, and h → L as κ → 0. Checked over random κ spanning 12 decades.
        var random = new Random(1234);
        const double length = 0.5, gain = 8.0;
        for (int i = 0; i < 10_000; i++)
        {
            double kappa = Math.Pow(10, -6 + 12 * random.NextDouble());
            double h = StepPolicy.ComputeStep(length, 0.0, double.MaxValue, gain, 1.0, kappa);
            Assert.True(kappa * h * gain < 1.0);
            Assert.True(h <= length);
        }
        Assert.Equal(length, StepPolicy.ComputeStep(length, 0.0, double.MaxValue, gain, 1.0, 1e-12), 9);
    }

    [Fact]
    public void StepNeverGrowsWithCurvatureAndClampsExtremes()
    {
        double previous = double.MaxValue;
        for (double kappa = 0.0; kappa < 1e6; kappa = kappa * 1.5 + 1e-7)
        {
            double h = StepPolicy.ComputeStep(0.2, 1e-3, 2.0, 4.0, 3.0, kappa);
            Assert.InRange(h, 1e-3, 2.0);
            Assert.True(h <= previous, $"step grew at κ = {kappa}");
            previous = h;
        }
        Assert.Equal(1e-3, StepPolicy.ComputeStep(0.2, 1e-3, 2.0, 4.0, 3.0, 1e9));
        Assert.Equal(1e-3, StepPolicy.ComputeStep(0.2, 1e-3, 2.0, 4.0, 3.0, double.NaN));
        Assert.Equal(StepPolicy.ComputeStep(0.2, 1e-3, 2.0, 4.0, 3.0, 7.0), StepPolicy.ComputeStep(0.2, 1e-3, 2.0, 4.0, 3.0, -7.0));
    }
}
