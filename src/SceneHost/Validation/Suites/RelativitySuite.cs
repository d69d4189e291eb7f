using System;
using System.Collections.Generic;
using System.Diagnostics;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Validation.Suites;

/// <summary>
/// Tier-2 geodesics against closed forms (charter §14.5): Schwarzschild deflection (orbit integral, weak-field
/// series, photon sphere), Kerr first integrals, and the Ellis wormhole (elliptic-integral deflection, throat
/// crossing). Rays are integrated with DOPRI5 through the renderer's own metrics and geodesic equations.
/// </summary>
public sealed class RelativitySuite : IValidationSuite
{
    private const double M = 1;

    public string Name => "relativity";
    public string Description => "Schwarzschild deflection and photon sphere, Kerr conserved quantities, Ellis wormhole deflection and throat crossing.";

    public SuiteResult Run()
    {
        var cases = new List<ValidationCase>();
        var series = new List<PlotSeries>();
        cases.Add(SchwarzschildDeflection(series));
        cases.Add(WeakField());
        cases.Add(PhotonSphere());
        cases.Add(KerrFirstIntegrals());
        cases.Add(KerrShadow());
        cases.Add(EllisDeflection());
        cases.Add(EllisThroatCrossing());
        return new SuiteResult(Name, cases,
            [new Plot("deflection", "Schwarzschild deflection against impact parameter (r = 1000 M to 1000 M)", "b / M", "deflection α (rad)", true, true, series)], []);
    }

    // ---- Schwarzschild (Kerr–Schild chart with a = 0: x, y, z are Schwarzschild r, θ, φ in Cartesian form) ----

    private static readonly KerrSchildMetric Hole = KerrSchildMetric.Schwarzschild(M);

    /// <summary>Exact swept azimuth from r_s in to periapsis and out to r_s: φ = 2∫ du/√(1/b² − u² + 2Mu³).</summary>
    internal static double ExactSweep(double b, double rs)
    {
        double lo = 0, hi = 1 / (3 * M);
        for (int i = 0; i < 200; i++) { double mid = 0.5 * (lo + hi); if (mid * mid * (1 - 2 * M * mid) < 1 / (b * b)) lo = mid; else hi = mid; }
        double u0 = 0.5 * (lo + hi), us = 1 / rs;
        // u = u0 − s²: G(u) = s²·H(u) with H smooth and positive, so the integrand 2/√H has no endpoint singularity.
        double Integrand(double s) { double u = u0 - s * s; return 2 / Math.Sqrt(u + u0 - 2 * M * (u * u + u * u0 + u0 * u0)); }
        return 2 * SpecialFunctions.GaussLegendre(Integrand, 0, Math.Sqrt(u0 - us), 64);
    }

    /// <summary>A null ray at x = −D, moving along +x in the z = 0 plane, with L/E = b exactly (y iterated to b·E).</summary>
    private static RayState4 Start<TMetric>(TMetric metric, double distance, double b, double z = 0) where TMetric : struct, IMetricField
    {
        double y = b;
        Vector4d x = default, p = default;
        for (int i = 0; i < 60; i++)
        {
            x = new Vector4d(0, -distance, y, z);
            metric.InverseMetric(in x, out Metric4 inv);
            // g^tt E² − 2 g^tx E + g^xx = 0 for the covariant momentum p = (−E, 1, 0, 0).
            double a = inv[0, 0], bb = -2 * inv[0, 1], c = inv[1, 1];
            double e = (-bb - Math.Sqrt(bb * bb - 4 * a * c)) / (2 * a);
            if (e < 0) e = (-bb + Math.Sqrt(bb * bb - 4 * a * c)) / (2 * a);
            p = new Vector4d(-e, 1, 0, 0);
            y = b * e;
        }
        metric.InverseMetric(in x, out Metric4 inverse);
        return new RayState4(in x, inverse.Apply(in p));
    }

    private static double Radius(in RayState4 s) => Math.Sqrt(s.X[1] * s.X[1] + s.X[2] * s.X[2] + s.X[3] * s.X[3]);

    /// <summary>DOPRI5 (abs = rel = tol) until <paramref name="stop"/>; the last step is located on <paramref name="eventValue"/> = 0 by bisection on the dense output.</summary>
    private static RayState4 Integrate<TMetric>(TMetric metric, RayState4 y, double tol, Func<RayState4, bool> stop, Func<RayState4, double> eventValue,
        Action<RayState4> onStep, out long steps) where TMetric : struct, IMetricField
    {
        var system = new GeodesicSystem<TMetric>(metric);
        var integrator = new DormandPrince5<RayState4>();
        var controller = new AdaptiveStepController(1e-9, 1e4, tol, tol);
        double h = 1e-2;
        for (steps = 0; steps < 500_000; steps++)
        {
            RayState4 next = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
            h = report.NextStep;
            if (!next.IsFinite()) return next;
            if (stop(next))
            {
                double lo = 0, hi = 1, fLo = eventValue(y);
                for (int i = 0; i < 80; i++)
                {
                    double mid = 0.5 * (lo + hi), fMid = eventValue(integrator.Interpolate(mid));
                    if (Math.Sign(fMid) == Math.Sign(fLo)) { lo = mid; fLo = fMid; } else hi = mid;
                }
                RayState4 located = integrator.Interpolate(0.5 * (lo + hi));
                onStep(located);
                return located;
            }
            onStep(next);
            y = next;
        }
        return y;
    }

    /// <summary>Swept azimuth of a Schwarzschild ray from r_s back out to r_s, or NaN when it is captured.</summary>
    private static double IntegratedSweep(double b, double distance, double tol, out long steps)
    {
        RayState4 start = Start(Hole, distance, b);
        double rs = Radius(in start), sweep = 0, last = Math.Atan2(start.X[2], start.X[1]);
        bool captured = false;
        Integrate(Hole, start, tol,
            s =>
            {
                if (Hole.IsInsideHorizon(in s.X, 0.01)) { captured = true; return true; }
                return s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3] > 0 && Radius(in s) >= rs;
            },
            s => captured ? 1 : Radius(in s) - rs,
            s =>
            {
                double angle = Math.Atan2(s.X[2], s.X[1]), d = angle - last;
                if (d > Math.PI) d -= 2 * Math.PI;
                if (d < -Math.PI) d += 2 * Math.PI;
                sweep += d; last = angle;
            }, out steps);
        return captured ? double.NaN : Math.Abs(sweep);
    }

    private ValidationCase SchwarzschildDeflection(List<PlotSeries> series)
    {
        var clock = Stopwatch.StartNew();
        const double distance = 1000;
        double worst = 0;
        long steps = 0;
        var measured = new List<(double, double)>();
        foreach (double b in new[] { 5.3, 6, 8, 12, 20, 35, 60, 100 })
        {
            double sweep = IntegratedSweep(b, distance, 1e-11, out long s);
            steps += s;
            double exact = ExactSweep(b, Math.Sqrt(distance * distance + b * b));
            worst = Math.Max(worst, Math.Abs(sweep - exact));
            measured.Add((b, sweep - Math.PI));
        }
        var exactCurve = new List<(double, double)>();
        for (double b = 5.25; b <= 100; b *= 1.05) exactCurve.Add((b, ExactSweep(b, Math.Sqrt(distance * distance + b * b)) - Math.PI));
        series.Add(new PlotSeries("exact (orbit integral)", exactCurve));
        series.Add(new PlotSeries("integrated geodesics (DOPRI5 1e-11)", measured));
        var weak = new List<(double, double)>();
        foreach (var (b, _) in exactCurve) weak.Add((b, 4 * M / b));
        series.Add(new PlotSeries("weak field 4M/b", weak, Dashed: true));
        // DOPRI5 at 1e-11 over a few hundred steps: ~1e-10 rad near the photon sphere (winding amplifies local errors).
        return new ValidationCase(Name, "schwarzschild-deflection", "|swept azimuth − orbit integral| for b = 5.3 … 100 M (rad)",
            "exact: φ = 2∫ du/√(1/b² − u² + 2Mu³) (Darwin 1959; Gauss–Legendre quadrature)", 3e-9, worst, steps, clock.Elapsed.TotalMilliseconds,
            "Kerr–Schild chart with a = 0, rays from r = 1000 M back to r = 1000 M");
    }

    private ValidationCase WeakField()
    {
        // α(b) at infinity by the same exact integral, against the series 4M/b + 15πM²/4b²; the residual must be the next term.
        const double b = 1000;
        double alpha = ExactSweep(b, double.PositiveInfinity) - Math.PI;
        double u = M / b, series = 4 * u + 15 * Math.PI / 4 * u * u;
        return new ValidationCase(Name, "weak-field-series", "|α_exact − (4M/b + 15πM²/4b²)| / ((128/3)(M/b)³) at b = 1000 M",
            "post-Newtonian expansion of the light deflection", 1.5, Math.Abs(alpha - series) / (128.0 / 3 * u * u * u), 0, 0,
            $"α = {alpha:R} rad");
    }

    private ValidationCase PhotonSphere()
    {
        var clock = Stopwatch.StartNew();
        // b_c = √27 M ≈ 5.196 M: 5.19 M must be captured, 5.20 M must escape (0.1 % either side).
        bool below = double.IsNaN(IntegratedSweep(5.19, 1000, 1e-11, out long s1));
        bool above = !double.IsNaN(IntegratedSweep(5.20, 1000, 1e-11, out long s2));
        return new ValidationCase(Name, "photon-sphere", "wrong outcomes among {b = 5.19 M captured, b = 5.20 M escapes}",
            "critical impact parameter √27 M of the photon sphere r = 3M", 0, (below ? 0 : 1) + (above ? 0 : 1), s1 + s2, clock.Elapsed.TotalMilliseconds, "");
    }

    private ValidationCase KerrFirstIntegrals()
    {
        var clock = Stopwatch.StartNew();
        var kerr = new KerrSchildMetric(M, 0.9);
        double worst = 0;
        long steps = 0;
        foreach (var (b, z) in new[] { (3.0, 2.0), (6.0, 0.0), (8.0, -3.0), (12.0, 5.0), (4.0, 4.0), (20.0, 1.0) })
        {
            RayState4 start = Start(kerr, 50, b, z);
            var f0 = FirstIntegrals.OfKerr(kerr, start);
            double scale = Math.Max(1, Math.Abs(f0.Carter));
            Integrate(kerr, start, 1e-10,
                s => kerr.IsInsideHorizon(in s.X, 0.05) || (Radius(in s) > 60 && s.X[1] * s.K[1] + s.X[2] * s.K[2] + s.X[3] * s.K[3] > 0),
                s => 0,
                s =>
                {
                    var f = FirstIntegrals.OfKerr(kerr, s);
                    worst = Math.Max(worst, Math.Abs(f.Energy - f0.Energy) / Math.Abs(f0.Energy));
                    worst = Math.Max(worst, Math.Abs(f.AngularMomentumZ - f0.AngularMomentumZ) / Math.Max(1, Math.Abs(f0.AngularMomentumZ)));
                    worst = Math.Max(worst, Math.Abs(f.Carter - f0.Carter) / scale);
                }, out long s);
            steps += s;
        }
        return new ValidationCase(Name, "kerr-first-integrals", "largest relative drift of E, L_z and Carter Q (a = 0.9, 6 rays, DOPRI5 tol 1e-10)",
            "conserved quantities of Kerr geodesics (Carter 1968)", 2e-9, worst, steps, clock.Elapsed.TotalMilliseconds, "Kerr–Schild chart; rays start at r = 50 M");
    }

    /// <summary>
    /// Bardeen (1973): the edge-on shadow of a Kerr hole is bounded by the spherical photon orbits, ξ = L/E and
    /// η = Q/E² as functions of their Boyer–Lindquist radius r ∈ [r₁, r₂] (prograde and retrograde circular orbits),
    /// seen at α = −ξ, β = √η. Returns the curve's radius in the screen direction φ (from the +α axis).
    /// </summary>
    private static double BardeenRadius(double a, double phi)
    {
        (double, double) Orbit(double r) => (-(r * r * r - 3 * M * r * r + a * a * r + a * a * M) / (a * (r - M)),
            r * r * r * (4 * a * a * M - r * (r - 3 * M) * (r - 3 * M)) / (a * a * (r - M) * (r - M)));
        double Angle(double r) { var (xi, eta) = Orbit(r); return Math.Atan2(Math.Sqrt(Math.Max(0, eta)), -xi); }
        double r1 = 2 * M * (1 + Math.Cos(2.0 / 3 * Math.Acos(-a / M))), r2 = 2 * M * (1 + Math.Cos(2.0 / 3 * Math.Acos(a / M)));
        bool rising = Angle(r2) > Angle(r1);
        double lo = r1, hi = r2;
        for (int i = 0; i < 200; i++) { double mid = 0.5 * (lo + hi); if ((Angle(mid) < phi) == rising) lo = mid; else hi = mid; }
        var (x, e) = Orbit(0.5 * (lo + hi));
        return Math.Sqrt(x * x + Math.Max(0, e));
    }

    private ValidationCase KerrShadow()
    {
        var clock = Stopwatch.StartNew();
        const double a = 0.9, distance = 1000;
        // A static observer on +x looking at the hole through its tetrad: right = +y (α), up = +z (the spin axis, β).
        var launch = new TetradLaunch(ObserverKind.Static, 0, new Double3(distance, 0, 0), new Double3(0, 1, 0), new Double3(0, 0, 1), new Double3(-1, 0, 0));
        var transport = new GeodesicTransport<KerrSchildMetric, DormandPrince5<RayState4>>(new KerrSchildMetric(M, a),
            new GeodesicSettings(tolerance: 1e-10, escapeRadius: 1.5 * distance, maxSteps: 200_000), launch, default);
        long steps = 0;
        double worst = 0;
        foreach (double degrees in new[] { 0.0, 45, 90, 135, 180 })
        {
            double phi = degrees * Math.PI / 180;
            bool Captured(double b)
            {
                // Far field: a static observer at D sees impact parameter b at angle ψ with sin ψ = b√(1 − 2M/D)/D.
                double psi = Math.Asin(b * Math.Sqrt(1 - 2 * M / distance) / distance);
                var local = new Double3(Math.Sin(psi) * Math.Cos(phi), Math.Sin(psi) * Math.Sin(phi), Math.Cos(psi));
                var sink = new NullSink();
                TransportResult r = transport.Advance(new RayState3(launch.Origin, launch.ToWorld(local)), ref sink);
                steps += r.Steps;
                return r.Termination == TerminationCode.Horizon;
            }
            double lo = 1.5, hi = 9;
            for (int i = 0; i < 16; i++) { double mid = 0.5 * (lo + hi); if (Captured(mid)) lo = mid; else hi = mid; }
            worst = Math.Max(worst, Math.Abs(0.5 * (lo + hi) - BardeenRadius(a, phi)));
        }
        // One pixel of a 512² film spanning ±8 M is 16/512 = 0.031 M; the far-field b(ψ) map is good to ~b·M/D ≈ 5e-3 M.
        return new ValidationCase(Name, "kerr-shadow", "largest |capture boundary − Bardeen's critical curve| over 5 screen directions (M), a = 0.9 edge-on",
            "Bardeen 1973 spherical photon orbits; observer tetrad at 1000 M", 16.0 / 512, worst, steps, clock.Elapsed.TotalMilliseconds,
            "boundary bisected along each direction to 1e-4 M");
    }

    // ---- Ellis wormhole r² = ℓ² + a², a = 1 (regular proper-length chart t, ℓ, θ, φ) ----

    private const double Throat = 1, WormholeStart = 200;
    private static readonly MorrisThorneMetric<EllisProfile> Ellis = new(new EllisProfile(Throat));

    private static RayState4 Ingoing(double b)
    {
        double r = Math.Sqrt(WormholeStart * WormholeStart + Throat * Throat);
        var x = new Vector4d(0, WormholeStart, Math.PI / 2, 0);
        Ellis.InverseMetric(in x, out Metric4 inv);
        return new RayState4(in x, inv.Apply(new Vector4d(-1, -Math.Sqrt(1 - b * b / (r * r)), 0, b)));
    }

    private ValidationCase EllisDeflection()
    {
        var clock = Stopwatch.StartNew();
        double worst = 0;
        long steps = 0;
        foreach (double b in new[] { 1.2, 2, 5 })
        {
            RayState4 end = Integrate(Ellis, Ingoing(b), 1e-11, s => s.K[1] > 0 && s.X[1] >= WormholeStart, s => s.X[1] - WormholeStart, _ => { }, out long s);
            steps += s;
            // Δφ = 2[K(k) − F(asin u_s, k)], k = a/b, u_s = b/r(ℓ_start).
            double k = Throat / b, us = b / Math.Sqrt(WormholeStart * WormholeStart + Throat * Throat);
            double exact = 2 * (SpecialFunctions.EllipticK(k) - SpecialFunctions.EllipticF(Math.Asin(us), k));
            worst = Math.Max(worst, Math.Abs(end.X[3] - exact));
        }
        return new ValidationCase(Name, "ellis-deflection", "|swept azimuth − 2[K(k) − F(asin u_s, k)]|, k = a/b, b = 1.2 … 5 a (rad)",
            "Ellis 1973 wormhole; elliptic integrals by Carlson's R_F", 5e-8, worst, steps, clock.Elapsed.TotalMilliseconds, "rays from ℓ = 200 a back to ℓ = 200 a");
    }

    private ValidationCase EllisThroatCrossing()
    {
        var clock = Stopwatch.StartNew();
        // b < a: no turning point, the ray crosses the throat to the other side (ℓ < 0, side −1).
        RayState4 end = Integrate(Ellis, Ingoing(0.5), 1e-11, s => s.X[1] <= -WormholeStart, s => s.X[1] + WormholeStart, _ => { }, out long steps);
        Ellis.ToScene(in end.X, out int side);
        // Δφ = 2∫₀^ℓ b dℓ / (√(ℓ² + a²)√(ℓ² + a² − b²)) from +ℓ to −ℓ.
        double exact = 2 * SpecialFunctions.GaussLegendre(l => 0.5 / (Math.Sqrt(l * l + 1) * Math.Sqrt(l * l + 1 - 0.25)), 0, WormholeStart, 400);
        double error = side == -1 ? Math.Abs(end.X[3] - exact) : double.PositiveInfinity;
        return new ValidationCase(Name, "ellis-throat-crossing", "ends on the far side (ℓ < 0); |swept azimuth − quadrature| (rad), b = 0.5 a",
            "Morris & Thorne 1988 traversable wormhole; chart side from the sign of ℓ", 5e-8, error, steps, clock.Elapsed.TotalMilliseconds, $"side {side}");
    }
}
