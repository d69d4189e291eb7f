using System;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>Kerr null geodesics: conservation of E, L_z, Q and g(k,k); Kerr–Schild vs Boyer–Lindquist.</summary>
public class KerrGeodesicTests
{
    private readonly ITestOutputHelper _out;
    public KerrGeodesicTests(ITestOutputHelper output) { _out = output; }

    private static readonly KerrSchildMetric Kerr = new(1, 0.9);

    /// <summary>A future-directed null ray at x with spatial tangent dir (k^t solved by the projector).</summary>
    private static RayState4 NullRay<TMetric>(TMetric m, Vector4d x, double kx, double ky, double kz) where TMetric : struct, IMetricField
    {
        var s = new RayState4(in x, new Vector4d(1, kx, ky, kz));
        new NullProjector().Project(in m, ref s);
        s.ConstraintDrift = 0;
        return s;
    }

    /// <summary>Worst relative drift of E, L_z, Q and |g(k,k)|/(k^t)² over the first rays of seed 5 from r ≈ 15 M.</summary>
    private static (double E, double L, double Q, double Norm, int Captured) MeasureDrift<TIntegrator>(double tol, double firstStep, int rays = 24)
        where TIntegrator : struct, IIntegrator<RayState4>
    {
        var rng = new Random(5);
        double worstE = 0, worstL = 0, worstQ = 0, worstNorm = 0;
        int captured = 0;
        for (int ray = 0; ray < rays; ray++)
        {
            // Start on a sphere r ≈ 15 M, aim roughly at the hole with a random offset: a mix of captures,
            // strong deflections and off-plane orbits (inclined, so Q ≠ 0 and θ oscillates).
            double th = 0.3 + 2.5 * rng.NextDouble(), ph = 6.28 * rng.NextDouble();
            var x = new Vector4d(0, 15 * Math.Sin(th) * Math.Cos(ph), 15 * Math.Sin(th) * Math.Sin(ph), 15 * Math.Cos(th));
            double kx = -x[1] / 15 + 1.1 * (rng.NextDouble() - 0.5), ky = -x[2] / 15 + 1.1 * (rng.NextDouble() - 0.5),
                kz = -x[3] / 15 + 1.1 * (rng.NextDouble() - 0.5);
            RayState4 start = NullRay(Kerr, x, kx, ky, kz);
            var i0 = FirstIntegrals.OfKerr(in Kerr, in start);
            double e0 = i0.Energy, scaleL = Math.Abs(i0.AngularMomentumZ) + e0, scaleQ = Math.Abs(i0.Carter) + e0 * e0;
            bool inside = false;
            GeodesicTestKit.Integrate<KerrSchildMetric, TIntegrator>(Kerr, start, tol,
                s =>
                {
                    inside = Kerr.IsInsideHorizon(in s.X, 0.05);
                    return inside || Kerr.RadiusAt(s.X[1], s.X[2], s.X[3]) > 60;
                },
                out _,
                s =>
                {
                    var i = FirstIntegrals.OfKerr(in Kerr, in s);
                    worstE = Math.Max(worstE, Math.Abs(i.Energy - e0) / e0);
                    worstL = Math.Max(worstL, Math.Abs(i.AngularMomentumZ - i0.AngularMomentumZ) / scaleL);
                    worstQ = Math.Max(worstQ, Math.Abs(i.Carter - i0.Carter) / scaleQ);
                    worstNorm = Math.Max(worstNorm, Math.Abs(i.NullNorm) / (s.K[0] * s.K[0]));
                }, null, 200_000, 1e4, firstStep);
            if (inside) captured++;
        }
        return (worstE, worstL, worstQ, worstNorm, captured);
    }

    [Fact]
    public void FirstIntegralsAreConservedByDopri5AtTolerance1e10()
    {
        var d = MeasureDrift<DormandPrince5<RayState4>>(1e-10, 1e-2);
        _out.WriteLine($"DOPRI5 tol 1e-10: captured {d.Captured}/24; max relative drift E {d.E:E2}, Lz {d.L:E2}, Q {d.Q:E2}, |g(k,k)|/(k^t)² {d.Norm:E2}");
        Assert.True(d.Captured > 0 && d.Captured < 24, "the sample should contain both fates");
        // Measured (seed 5, 24 rays, 5 captured): E 1.0e-10, Lz 6.7e-11, Q 4.8e-11, g(k,k)/(k^t)² 1.8e-10 —
        // DOPRI5's per-step tolerance 1e-10 accumulated over a few hundred steps, no projection. Bound: 2e-9,
        // ~10× the worst measured component.
        Assert.True(d.E < 2e-9 && d.L < 2e-9 && d.Q < 2e-9 && d.Norm < 2e-9,
            $"drift E {d.E:E2}, Lz {d.L:E2}, Q {d.Q:E2}, norm {d.Norm:E2}");
    }

    [Fact]
    public void FirstIntegralsUnderRkf45AndFixedStepRk4()
    {
        // The first 8 of the same rays (2 captured), to keep the test fast.
        var f = MeasureDrift<RungeKuttaFehlberg45<RayState4>>(1e-10, 1e-2, rays: 8);
        _out.WriteLine($"RKF45 tol 1e-10: E {f.E:E2}, Lz {f.L:E2}, Q {f.Q:E2}, norm {f.Norm:E2}, captured {f.Captured}");
        // Fixed-step RK4 at Δλ = 0.02 (k^t ≈ 1, so ≈ 0.02 M per step; error ∝ h⁴, largest near r₊ of captured rays).
        var r = MeasureDrift<RungeKutta4<RayState4>>(1e-10, 2e-2, rays: 8);
        _out.WriteLine($"RK4 h = 0.02: E {r.E:E2}, Lz {r.L:E2}, Q {r.Q:E2}, norm {r.Norm:E2}, captured {r.Captured}");
        // RKF45 propagates its 4th-order solution, so at the same tolerance it drifts ~100× more than DOPRI5
        // (measured: E 1.2e-8, L_z 2.9e-9, Q 5.5e-9, norm 2.7e-8). RK4 at h = 0.02 measured E 5.8e-7, L_z 9.7e-8,
        // Q 4.5e-7, norm 3.4e-7. Bounds ≈ 10× the worst measured: RKF45 3e-7, RK4 5e-6.
        Assert.True(Math.Max(Math.Max(f.E, f.L), Math.Max(f.Q, f.Norm)) < 3e-7, "RKF45 bound");
        Assert.True(Math.Max(Math.Max(r.E, r.L), Math.Max(r.Q, r.Norm)) < 5e-6, "RK4 bound");
    }

    [Fact]
    public void CarterConstantReducesToTotalAngularMomentumForSchwarzschild()
    {
        // a = 0: Q + L_z² = |x × p|² (spatial rotations are Killing and act linearly on KS x, y, z), an
        // independent check of the θ-momentum conversion p_θ = cotθ (x p_x + y p_y) − r sinθ p_z.
        var hole = KerrSchildMetric.Schwarzschild(1);
        var rng = new Random(3);
        for (int i = 0; i < 10; i++)
        {
            var x = new Vector4d(0, 10 * rng.NextDouble() - 5, 10 * rng.NextDouble() - 5, 10 * rng.NextDouble() - 5);
            if (hole.IsInsideHorizon(in x, 0.1)) continue;
            RayState4 s = NullRay(hole, x, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5, rng.NextDouble() - 0.5);
            var fi = FirstIntegrals.OfKerr(in hole, in s);
            hole.Metric(in s.X, out Metric4 g);
            Vector4d p = g.Apply(in s.K);
            double lx = x[2] * p[3] - x[3] * p[2], ly = x[3] * p[1] - x[1] * p[3], lz = x[1] * p[2] - x[2] * p[1];
            double total = lx * lx + ly * ly + lz * lz;
            Assert.Equal(total, fi.Carter + fi.AngularMomentumZ * fi.AngularMomentumZ, 1e-11 * (1 + total));
        }
    }

    [Fact]
    public void HamiltonianFormTracesTheSameRayAndKeepsEnergyExactly()
    {
        RayState4 start = NullRay(Kerr, new Vector4d(0, 12, 1, 3), -1, 0.3, -0.2);
        double tEnd = 40;
        RayState4 second = GeodesicTestKit.Integrate(Kerr, start, 1e-11, s => s.Lambda >= tEnd, out _,
            eventValue: s => s.Lambda - tEnd);

        // Same ray in canonical form: p = g·k; DOPRI5 steps to the same λ.
        Kerr.Metric(in start.X, out Metric4 g0);
        var hs = new RayState4(in start.X, g0.Apply(in start.K));
        var system = new HamiltonianGeodesicSystem<KerrSchildMetric>(Kerr);
        var integrator = new DormandPrince5<RayState4>();
        var controller = new AdaptiveStepController(1e-9, 1e3, 1e-11, 1e-11);
        double h = 1e-2, e0 = -hs.K[0], worstE = 0;
        while (hs.Lambda < tEnd)
        {
            RayState4 next = controller.Advance(ref integrator, ref system, in hs, Math.Min(h, tEnd - hs.Lambda), out var report);
            h = report.NextStep;
            hs = next;
            worstE = Math.Max(worstE, Math.Abs(-hs.K[0] - e0));
        }
        // ∂_t g ≡ 0 makes dp_t/dλ exactly zero in every stage, so p_t never changes at all.
        Assert.Equal(0.0, worstE);
        // Two formulations at tol 1e-11 over λ = 40 near r ~ 10 M: positions agree to ~1e-9 (10× margin).
        for (int mu = 0; mu < 4; mu++) Assert.Equal(second.X[mu], hs.X[mu], 1e-8);
    }

    /// <summary>Equatorial (z = 0) ray from BL radius rs with L/E = b; returns the swept azimuth back at rs.</summary>
    private static double KerrSchildSweep(double rs, double b, double a)
    {
        var m = new KerrSchildMetric(1, a);
        // x + iy = (r + ia)e^{iφ̃} at φ̃ = 0: BL radius exactly rs. p = (−1, px, (b + a px)/rs, 0) gives L = b.
        var x = new Vector4d(0, rs, a, 0);
        m.InverseMetric(in x, out Metric4 inv);
        var p0 = new Vector4d(-1, 0, b / rs, 0);
        var d = new Vector4d(0, 1, a / rs, 0);
        double A = inv.Norm(in d), B = 2 * inv.Dot(in p0, in d), C = inv.Norm(in p0);
        double disc = Math.Sqrt(B * B - 4 * A * C);
        RayState4 start = default;
        foreach (double px in new[] { (-B + disc) / (2 * A), (-B - disc) / (2 * A) })
        {
            Vector4d k = inv.Apply(p0 + d * px);
            if (x[1] * k[1] + x[2] * k[2] < 0) start = new RayState4(in x, in k);
        }
        double sweep = 0, last = Math.Atan2(x[2], x[1]);
        double R(in RayState4 s) => m.RadiusAt(s.X[1], s.X[2], s.X[3]);
        GeodesicTestKit.Integrate(m, start, 1e-11, s => s.X[1] * s.K[1] + s.X[2] * s.K[2] > 0 && R(in s) >= rs, out _,
            s =>
            {
                double ang = Math.Atan2(s.X[2], s.X[1]), dd = ang - last;
                if (dd > Math.PI) dd -= 2 * Math.PI;
                if (dd < -Math.PI) dd += 2 * Math.PI;
                sweep += dd; last = ang;
            },
            s => R(in s) - rs);
        return sweep;
    }

    private static double BoyerLindquistSweep(double rs, double b, double a)
    {
        var m = new BoyerLindquistKerrMetric(1, a);
        var x = new Vector4d(0, rs, Math.PI / 2, 0);
        m.InverseMetric(in x, out Metric4 inv);
        double rest = inv[0, 0] - 2 * inv[0, 3] * b + inv[3, 3] * b * b;
        var p = new Vector4d(-1, -Math.Sqrt(-rest / inv[1, 1]), 0, b);
        var start = new RayState4(in x, inv.Apply(in p));
        RayState4 end = GeodesicTestKit.Integrate(m, start, 1e-11, s => s.K[1] > 0 && s.X[1] >= rs, out _,
            eventValue: s => s.X[1] - rs);
        return end.X[3] - start.X[3];
    }

    [Theory]
    [InlineData(10.0)]
    [InlineData(-10.0)]
    [InlineData(30.0)]
    public void KerrSchildAndBoyerLindquistGiveTheSameEquatorialDeflection(double b)
    {
        // From and back to the same BL radius, the KS azimuth shift ∫ a dr/Δ and the offset atan(a/r) cancel,
        // so the swept angles must agree. Both at tol 1e-11: measured differences 2.5e-11..2.5e-10 (bound 1e-8
        // leaves room for the BL chart's stiffer radial equation near the photon region).
        const double rs = 500, a = 0.9;
        double ks = KerrSchildSweep(rs, b, a), bl = BoyerLindquistSweep(rs, b, a);
        _out.WriteLine($"b = {b}: KS {ks:R}, BL {bl:R}, diff {Math.Abs(ks - bl):E2}");
        Assert.True(Math.Abs(ks - bl) < 1e-8, $"KS {ks:R} vs BL {bl:R}");
        // Frame dragging: prograde (b > 0) rays are deflected less than retrograde ones at the same |b|.
        if (b == 10) Assert.True(Math.Abs(ks) < Math.Abs(KerrSchildSweep(rs, -b, a)));
    }

    [Fact]
    public void RaysThroughTheSpinAxisAreRegularInKerrSchild()
    {
        // The Kerr–Schild chart has no pole: a ray crossing x = y = 0 (θ = 0 in BL, where BL and spherical
        // codes divide by sinθ) must integrate with the same accuracy as any other. Checked through E and the
        // null norm (L_z is ~0 and Q's BL form is singular exactly on the axis).
        RayState4 start = NullRay(Kerr, new Vector4d(0, 1e-7, 0, 30), -0.05, 1e-9, -1);
        var i0 = FirstIntegrals.OfKerr(in Kerr, in start);
        double worstE = 0, worstNorm = 0, closest = double.PositiveInfinity;
        GeodesicTestKit.Integrate(Kerr, start, 1e-10, s => s.X[3] < -30 || Kerr.IsInsideHorizon(in s.X, 0.05), out _,
            s =>
            {
                var i = FirstIntegrals.OfKerr(in Kerr, in s);
                worstE = Math.Max(worstE, Math.Abs(i.Energy - i0.Energy) / i0.Energy);
                worstNorm = Math.Max(worstNorm, Math.Abs(i.NullNorm) / (s.K[0] * s.K[0]));
                if (s.X[3] > 3) closest = Math.Min(closest, Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2]));
            });
        Assert.True(closest < 0.1, $"the ray should pass near the axis, closest {closest}");
        // Same bound as the generic conservation test above.
        Assert.True(worstE < 2e-9 && worstNorm < 2e-9, $"E drift {worstE:E2}, norm {worstNorm:E2}");
    }
}
