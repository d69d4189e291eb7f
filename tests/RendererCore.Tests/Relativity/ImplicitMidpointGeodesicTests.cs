using System;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The implicit midpoint rule on the Hamiltonian form H = ½ g^μν p_μ p_ν (canonical x^μ, p_μ) over a long,
/// bound, inclined timelike orbit of Kerr (a = 0.6, Kerr–Schild chart, r ≈ 8.5–23 M, ~40 radial periods): a
/// symplectic method keeps H (the mass-shell constraint, −½ here; the same function as the null constraint)
/// and Carter's Q within a bounded band, and the quadratic invariant L_z = x p_y − y p_x exactly, where the
/// non-symplectic RK4 drifts secularly. E = −p_t is exact for both, because its force ½∂_t g is identically zero.
/// </summary>
public class ImplicitMidpointGeodesicTests
{
    private const double Spin = 0.6;
    private static readonly KerrSchildMetric Hole = new(1, Spin);
    private readonly ITestOutputHelper _out;
    public ImplicitMidpointGeodesicTests(ITestOutputHelper output) { _out = output; }

    /// <summary>At (12, 0, 0), p = (−E, p_x, L/12, p_z) with E = 0.97, L_z = 3.8, p_z = 0.12 and p_x on the mass shell.</summary>
    private static RayState4 BoundOrbitStart()
    {
        var x = new Vector4d(0, 12, 0, 0);
        Hole.InverseMetric(in x, out Metric4 inv);
        double pt = -0.97, py = 3.8 / 12, pz = 0.12;
        // g^xx p_x² + 2(g^tx p_t + g^xy p_y + g^xz p_z) p_x + (rest of g^μν p_μ p_ν) + 1 = 0.
        double b = 2 * (inv[0, 1] * pt + inv[1, 2] * py + inv[1, 3] * pz);
        double c = inv[0, 0] * pt * pt + inv[2, 2] * py * py + inv[3, 3] * pz * pz
                   + 2 * (inv[0, 2] * pt * py + inv[0, 3] * pt * pz + inv[2, 3] * py * pz) + 1;
        double px = GeodesicTestKit.PositiveRoot(inv[1, 1], b, c);
        return new RayState4(in x, new Vector4d(pt, px, py, pz));
    }

    private static double Hamiltonian(in RayState4 s)
    {
        Hole.InverseMetric(in s.X, out Metric4 inv);
        return 0.5 * inv.Norm(in s.K);
    }

    /// <summary>Carter's constant of a timelike geodesic: the null form of <see cref="FirstIntegrals.OfKerr(in KerrSchildMetric, in RayState4)"/> + a²cos²θ·μ².</summary>
    private static FirstIntegrals Integrals(in RayState4 s)
    {
        Hole.InverseMetric(in s.X, out Metric4 inv);
        var f = FirstIntegrals.OfKerr(in Hole, new RayState4(in s.X, inv.Apply(in s.K)));
        double ct = s.X[3] / Hole.RadiusAt(s.X[1], s.X[2], s.X[3]);
        return new FirstIntegrals(f.Energy, f.AngularMomentumZ, f.Carter + Spin * Spin * ct * ct, f.NullNorm);
    }

    private readonly record struct Drift(double HEarly, double HLate, double QEarly, double QLate, double Lz, double E,
        double RMin, double RMax, double MeanIterations);

    /// <summary>Fixed steps h over n steps; max deviations of H and Q in the first and last tenth, final L_z and E drift.</summary>
    private static Drift Run<TIntegrator>(double h, int n) where TIntegrator : struct, IIntegrator<RayState4>
    {
        var system = new HamiltonianGeodesicSystem<KerrSchildMetric>(Hole);
        var integrator = new TIntegrator();
        RayState4 y = BoundOrbitStart();
        double h0 = Hamiltonian(in y);
        FirstIntegrals f0 = Integrals(in y);
        double hEarly = 0, hLate = 0, qEarly = 0, qLate = 0, rMin = double.MaxValue, rMax = 0, iterations = 0;
        for (int i = 1; i <= n; i++)
        {
            y = integrator.Step(ref system, in y, h, 0, 0, out _);
            if (integrator is ImplicitMidpoint<RayState4> im) iterations += im.LastIterations;
            double dh = Math.Abs(Hamiltonian(in y) - h0), dq = Math.Abs(Integrals(in y).Carter - f0.Carter) / f0.Carter;
            if (i <= n / 10) { hEarly = Math.Max(hEarly, dh); qEarly = Math.Max(qEarly, dq); }
            if (i > n - n / 10) { hLate = Math.Max(hLate, dh); qLate = Math.Max(qLate, dq); }
            double r = Hole.RadiusAt(y.X[1], y.X[2], y.X[3]);
            rMin = Math.Min(rMin, r); rMax = Math.Max(rMax, r);
        }
        FirstIntegrals f = Integrals(in y);
        return new Drift(hEarly, hLate, qEarly, qLate, Math.Abs(f.AngularMomentumZ - f0.AngularMomentumZ) / Math.Abs(f0.AngularMomentumZ),
            Math.Abs(f.Energy - f0.Energy) / f0.Energy, rMin, rMax, iterations / n);
    }

    [Fact]
    public void SymplecticDriftStaysBoundedWhereRk4DriftsSecularly()
    {
        const double h = 2;
        const int n = 8000; // τ = 16 000 M: ~40 radial periods
        Drift mid = Run<ImplicitMidpoint<RayState4>>(h, n);
        Drift rk4 = Run<RungeKutta4<RayState4>>(h, n);
        _out.WriteLine($"orbit r ∈ [{mid.RMin:F2}, {mid.RMax:F2}] M; midpoint {mid.MeanIterations:F2} iterations/step");
        _out.WriteLine($"implicit midpoint: |ΔH| early {mid.HEarly:E3} late {mid.HLate:E3}; |ΔQ|/Q early {mid.QEarly:E3} late {mid.QLate:E3}; ΔL_z {mid.Lz:E2}; ΔE {mid.E:E2}");
        _out.WriteLine($"RK4:               |ΔH| early {rk4.HEarly:E3} late {rk4.HLate:E3}; |ΔQ|/Q early {rk4.QEarly:E3} late {rk4.QLate:E3}; ΔL_z {rk4.Lz:E2}; ΔE {rk4.E:E2}");
        // Measured (h = 2 M, 8000 steps): midpoint |ΔH| 4.05e-5 in both the first and the last tenth, |ΔQ|/Q 2.0e-5 →
        // 1.9e-5, ΔL_z 8.4e-13 (rounding of ~70 000 stage solves at 1e-14), ~8 iterations per step; RK4 |ΔH| 7.2e-8 →
        // 6.7e-7 (9.4×, linear in time), |ΔQ|/Q 8.4e-7 → 7.9e-6, ΔL_z 4.2e-6. RK4's fourth order wins in absolute terms
        // at this length; the point checked is the shape: a bounded band (≤ 1.5× growth admits the sampling of the
        // oscillation in two windows) versus secular growth (≥ 3× between windows 0.1 and 0.9 of the run apart, where
        // linear drift predicts 9×).
        Assert.InRange(mid.RMin, 8, 11); // the orbit is the bound, eccentric one intended (no plunge, no escape)
        Assert.InRange(mid.RMax, 20, 26);
        Assert.True(mid.HLate <= 1.5 * mid.HEarly, $"midpoint H band grew: {mid.HEarly:E3} → {mid.HLate:E3}");
        Assert.True(mid.QLate <= 1.5 * mid.QEarly, $"midpoint Q band grew: {mid.QEarly:E3} → {mid.QLate:E3}");
        Assert.True(rk4.HLate >= 3 * rk4.HEarly, $"RK4 H drift not secular: {rk4.HEarly:E3} → {rk4.HLate:E3}");
        // L_z is a quadratic invariant, which the implicit midpoint rule conserves exactly up to the solve and rounding.
        Assert.True(mid.Lz < 1e-11, $"midpoint L_z drift {mid.Lz:E3}");
        Assert.True(rk4.Lz > 100 * mid.Lz, $"RK4 L_z drift {rk4.Lz:E3} vs midpoint {mid.Lz:E3}");
        // p_t is never changed (its force is exactly 0); E is recomputed through g·(g⁻¹p), which rounds (1.1e-16).
        Assert.True(mid.E < 1e-14 && rk4.E < 1e-14, $"E drift {mid.E:E2} / {rk4.E:E2}: p_t has zero force in a stationary chart");
    }

    [Fact]
    public void ConvergesAtSecondOrder()
    {
        // Reference: RK4 at h = 1/64 (its error ~ (1/64)⁴·C is ~10⁶ below the midpoint errors compared).
        const double duration = 200;
        RayState4 reference = FixedSteps<RungeKutta4<RayState4>>(duration, 64 * 200);
        double coarse = Distance(FixedSteps<ImplicitMidpoint<RayState4>>(duration, 200), reference);
        double fine = Distance(FixedSteps<ImplicitMidpoint<RayState4>>(duration, 400), reference);
        double observed = Math.Log2(coarse / fine);
        _out.WriteLine($"e(h=1) {coarse:E3}, e(h=0.5) {fine:E3}, observed order {observed:F3}");
        // Asymptotic regime on this orbit: the O(h) correction to the order is ≲ 0.1 at h = 1 (orbital time scale
        // r^1.5 ≳ 25 M per radian); the band admits only that.
        Assert.InRange(observed, 1.9, 2.1);
    }

    private static RayState4 FixedSteps<TIntegrator>(double duration, int n) where TIntegrator : struct, IIntegrator<RayState4>
    {
        var system = new HamiltonianGeodesicSystem<KerrSchildMetric>(Hole);
        var integrator = new TIntegrator();
        RayState4 y = BoundOrbitStart();
        for (int i = 0; i < n; i++) y = integrator.Step(ref system, in y, duration / n, 0, 0, out _);
        return y;
    }

    private static double Distance(in RayState4 a, in RayState4 b)
    {
        double m = 0;
        for (int i = 0; i < 4; i++) m = Math.Max(m, Math.Max(Math.Abs(a.X[i] - b.X[i]), Math.Abs(a.K[i] - b.K[i])));
        return m;
    }
}
