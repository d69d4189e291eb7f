using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Tests.Relativity;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>Fresnel drag in the Gordon metric: Fizeau's tube and transverse flow, against special-relativistic closed forms.</summary>
public class MovingMediumTests
{
    private const double Tol = 1e-12;

    private static GordonMetric<SlabIndex, MediumVelocityField, FieldVolumes> Tube(double n, Double3 v) =>
        new(new SlabIndex(n, 1, 11, 0.2), new MediumVelocityField([VelocityRegion.Everywhere(VelocityProfile.Uniform(v))]));

    /// <summary>A future-directed null ray from (0, x0, 0, 0) along +x, k^t solved on the light cone (n = 1 there).</summary>
    private static RayState4 Launch<TMetric>(TMetric m, double x0) where TMetric : struct, IMetricField
    {
        var s = new RayState4(new Vector4d(0, x0, 0, 0), new Vector4d(1, 1, 0, 0));
        new NullProjector().Project(in m, ref s);
        return s;
    }

    private static List<RayState4> Path<TMetric>(TMetric m, double x0, double xEnd) where TMetric : struct, IMetricField
    {
        var states = new List<RayState4> { Launch(m, x0) };
        GeodesicTestKit.Integrate(m, states[0], Tol, s => s.X[1] >= xEnd, out _, states.Add, maxStep: 0.5);
        return states;
    }

    /// <summary>x^0 where the path crosses x = <paramref name="x"/> (linear between steps: exact where x(t) is linear).</summary>
    private static double TimeAt(List<RayState4> path, double x)
    {
        for (int i = 1; i < path.Count; i++)
            if (path[i].X[1] >= x)
            {
                double f = (x - path[i - 1].X[1]) / (path[i].X[1] - path[i - 1].X[1]);
                return path[i - 1].X[0] + f * (path[i].X[0] - path[i - 1].X[0]);
            }
        throw new InvalidOperationException("path does not reach x");
    }

    [Theory]
    [InlineData(1.5, 0.5)]
    [InlineData(1.33, 0.1)]
    [InlineData(2.0, -0.3)]
    [InlineData(1.5, 0.0)]
    public void FizeauTubeTimeOfFlightIsRelativisticVelocityAddition(double n, double v)
    {
        // Against the flow 1/n + v must stay positive, else the medium drags the light backwards (v = −0.3 at n = 2: 0.2).
        // Tube walls at x = 1 and 11 (width 0.2): on [3, 9] a wall is ≥ 10 w away, leaving n − n₀ ≈ 2(n₀ − 1)e⁻²⁰ ≈ 4e-9(n₀ − 1).
        var path = Path(Tube(n, new Double3(v, 0, 0)), 0, 12);
        double L = 6, measured = TimeAt(path, 9) - TimeAt(path, 3);
        double expected = L * (1 + v / n) / (1 / n + v);
        // The residual wall index 4e-9(n₀ − 1) shifts 1/w by ≲ 4e-9 relative; the integrator at 1e-12 adds ~1e-11.
        // Inside the plateau x(t) is linear, so interpolating between steps is exact. Relative 1e-8 bounds both.
        Assert.True(Math.Abs(measured / expected - 1) < 1e-8, $"Δt = {measured:R}, L(1 + v/n)/(1/n + v) = {expected:R}");
    }

    [Fact]
    public void FizeauFirstOrderIsFresnelDragCoefficient()
    {
        // w = (1/n + v)/(1 + v/n) = 1/n + (1 − 1/n²) v + O(v²): the drag coefficient from two small-v tubes.
        const double n = 1.5, v = 1e-4;
        double tPlus = TimeAt(Path(Tube(n, new Double3(v, 0, 0)), 0, 12), 9) - TimeAt(Path(Tube(n, new Double3(v, 0, 0)), 0, 12), 3);
        double tMinus = TimeAt(Path(Tube(n, new Double3(-v, 0, 0)), 0, 12), 9) - TimeAt(Path(Tube(n, new Double3(-v, 0, 0)), 0, 12), 3);
        double drag = (6 / tPlus - 6 / tMinus) / (2 * v);
        // Central difference in v: the O(v²) term cancels, O(v²) ≈ 1e-8 remains; timing noise 1e-11/1e-4 = 1e-7. Bound 1e-6.
        Assert.Equal(1 - 1 / (n * n), drag, 1e-6);
    }

    [Theory]
    [InlineData(1.5, 0.5)]
    [InlineData(1.33, 0.2)]
    public void RayPerpendicularInTheMediumFrameTiltsByGammaNV(double n, double v)
    {
        // Medium moving along y. In its rest frame light crosses along x' at speed 1/n: k' ∝ (1, 1/n, 0, 0);
        // boosting along y gives k ∝ (γ, 1/n, γv, 0), so the lab direction has tan θ = dy/dx = γ n v.
        double gamma = 1 / Math.Sqrt(1 - v * v);
        GordonMetric<SlabIndex, MediumVelocityField, FieldVolumes> m = Tube(n, new Double3(0, v, 0));
        var start = new RayState4(new Vector4d(0, 5, 0, 0), new Vector4d(gamma, 1 / n, gamma * v, 0));
        m.Metric(in start.X, out Metric4 g);
        // The boosted vector must lie on ĝ's light cone: an independent check of the tensor (rounding: 1e-14).
        Assert.True(Math.Abs(g.Norm(in start.K)) < 1e-14, $"ĝ(k, k) = {g.Norm(in start.K)}");
        RayState4 end = GeodesicTestKit.Integrate(m, start, Tol, s => s.X[1] >= 8, out _);
        double tanTheta = (end.X[2] - start.X[2]) / (end.X[1] - start.X[1]);
        // In the plateau the geodesic is straight; the 1e-12 integrator and the 4e-9 residual wall index bound it.
        Assert.Equal(gamma * n * v, tanTheta, 1e-8);
    }

    [Theory]
    [InlineData(1.5, 0.5)]
    [InlineData(1.33, 0.2)]
    [InlineData(2.0, -0.3)]
    public void RayEnteringAlongXFromVacuumIsDraggedAlongTheFlow(double n, double v)
    {
        // Flow along y, slab varying in x: k_t and k_y are conserved. Entering along x from vacuum, k_y = 0 and
        // k_t = −ω, so inside k^y = (n² − 1)γ²vω, k^x = ω√(1 + (n² − 1)γ²), k^t = ω(1 + (n² − 1)γ²):
        // tan θ = (n² − 1)γ²v/√(1 + (n² − 1)γ²), dx/dt = 1/√(1 + (n² − 1)γ²) (→ 1/n and Fresnel's (1 − 1/n²)v as v → 0).
        double gamma2 = 1 / (1 - v * v), q = 1 + (n * n - 1) * gamma2;
        // Launch at x = −2 (15 w before the wall, n − 1 ≈ e⁻³⁰): really in vacuum, so k_y = 0 holds.
        var path = Path(Tube(n, new Double3(0, v, 0)), -2, 9);
        int i3 = path.FindIndex(s => s.X[1] >= 3), i9 = path.Count - 1;
        RayState4 a = path[i3], b = path[i9];
        double dx = b.X[1] - a.X[1];
        // Same bounds as the Fizeau tube: residual wall index 4e-9 relative, integrator 1e-11.
        Assert.Equal((n * n - 1) * gamma2 * v / Math.Sqrt(q), (b.X[2] - a.X[2]) / dx, 1e-8);
        Assert.Equal(1 / Math.Sqrt(q), dx / (b.X[0] - a.X[0]), 1e-8);
    }
}
