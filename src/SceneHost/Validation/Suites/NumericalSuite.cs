using System;
using System.Collections.Generic;
using System.Diagnostics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.SceneHost.Validation.Suites;

/// <summary>
/// Numerics (charter §14.5): step-halving convergence orders against the fish-eye's exact circular rays,
/// DOPRI5's error against its tolerance, constraint drift along a ray and its projection.
/// </summary>
public sealed class NumericalSuite : IValidationSuite
{
    private const double R = 1, ArcLength = 3;
    private static readonly Double3 Start = new(-0.3, 0.4, 0.2), Direction = new Double3(0.3, 0.2, 1).Normalized();

    public string Name => "numerical";
    public string Description => "Step-halving convergence order, error against tolerance, constraint drift and projection.";

    public SuiteResult Run()
    {
        SceneSnapshot lens = ValidationTracer.Snapshot(new FieldSourceDesc { Path = "fields/eye", Curve = FieldCurveType.MaxwellFishEye, Amplitude = 2, ROuter = 8, ProfileRadius = R });
        var cases = new List<ValidationCase>();
        var orderSeries = new List<PlotSeries>();
        foreach (var (kind, order, h0) in new[] { (IntegratorKind.Euler, 1, 0.004), (IntegratorKind.Midpoint, 2, 0.02), (IntegratorKind.Verlet, 2, 0.02), (IntegratorKind.RK4, 4, 0.05) })
            cases.Add(Order(lens, kind, order, h0, orderSeries));
        var tolSeries = new List<PlotSeries>();
        cases.Add(ToleranceFollowing(lens, tolSeries));
        var driftSeries = new List<PlotSeries>();
        cases.AddRange(Drift(lens, driftSeries));
        return new SuiteResult(Name, cases,
        [
            new Plot("convergence", "Error at arc length 3 against step size (fish-eye, exact circle)", "step h", "|x − x_exact|", true, true, orderSeries),
            new Plot("tolerance", "DOPRI5 error against tolerance", "tolerance", "|x − x_exact|", true, true, tolSeries),
            new Plot("drift", "Constraint drift | |p| − n | / n along a fish-eye ray", "arc length", "drift", false, true, driftSeries),
        ], []);
    }

    /// <summary>Exact position at arc length s on the fish-eye ray from <see cref="Start"/> (a circle of power −R² about the lens centre).</summary>
    private static Double3 Exact(double s)
    {
        Double3 normal = Double3.Cross(Start, Direction).Normalized();
        var m = Double3.Cross(normal, Direction);
        // Centre c = P + ρ·σm with |c|² − ρ² = −R² (the circle cuts the sphere |x| = R at antipodes).
        double pm = Double3.Dot(Start, m);
        double sigma = pm > 0 ? -1 : 1;
        double rho = (Start.LengthSquared() + R * R) / (2 * Math.Abs(pm));
        Double3 c = Start + m * (sigma * rho);
        double a = s / rho;
        return c + (Start - c) * Math.Cos(a) + Direction * (rho * Math.Sin(a));
    }

    private static double FinalError(SceneSnapshot lens, IntegratorKind kind, double h, double tolerance, out long steps)
    {
        bool adaptive = kind is IntegratorKind.DOPRI5 or IntegratorKind.RKF45;
        int maxSteps = adaptive ? 1_000_000 : (int)Math.Round(ArcLength / h);
        var settings = ValidationTracer.Settings(kind, h, tolerance, maxSteps);
        var (r, _) = ValidationTracer.Trace(lens, settings, Start, Direction, adaptive ? ArcLength : double.PositiveInfinity);
        steps = r.Steps;
        // Compared at the arc length the transport itself reports: its s is integrated to the same order.
        return (r.Final.Position - Exact(r.Final.PathLength)).Length();
    }

    private ValidationCase Order(SceneSnapshot lens, IntegratorKind kind, int order, double h0, List<PlotSeries> series)
    {
        var clock = Stopwatch.StartNew();
        var points = new List<(double, double)>();
        long steps = 0;
        for (int k = 0; k < 3; k++)
        {
            double h = h0 / (1 << k);
            points.Add((h, FinalError(lens, kind, h, 1e-10, out long s)));
            steps += s;
        }
        double p1 = Math.Log2(points[0].Item2 / points[1].Item2), p2 = Math.Log2(points[1].Item2 / points[2].Item2);
        series.Add(new PlotSeries($"{kind} (observed)", points));
        series.Add(new PlotSeries($"slope {order}", points.ConvertAll(p => (p.Item1, points[0].Item2 * Math.Pow(p.Item1 / h0, order))), Dashed: true));
        return new ValidationCase(Name, $"order-{kind}", $"observed order log₂(e(h)/e(h/2)) at h = {h0}, {h0 / 2}; |p − {order}|",
            "convergence order of the method (closed-form fish-eye circle as reference)", 0.35, Math.Max(Math.Abs(p1 - order), Math.Abs(p2 - order)),
            steps, clock.Elapsed.TotalMilliseconds, $"observed orders {p1:F3}, {p2:F3}");
    }

    private ValidationCase ToleranceFollowing(SceneSnapshot lens, List<PlotSeries> series)
    {
        var clock = Stopwatch.StartNew();
        var points = new List<(double, double)>();
        long steps = 0;
        foreach (double tol in new[] { 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10 })
        {
            points.Add((tol, FinalError(lens, IntegratorKind.DOPRI5, 0.05, tol, out long s)));
            steps += s;
        }
        series.Add(new PlotSeries("DOPRI5", points));
        series.Add(new PlotSeries("error = tolerance", points.ConvertAll(p => (p.Item1, p.Item1)), Dashed: true));
        // Proportionality: 10⁴× tighter tolerance (1e-6 → 1e-10) must cut the error by ≥ 10³ (local error ∝ tol).
        double ratio = points[1].Item2 / points[5].Item2;
        return new ValidationCase(Name, "dopri5-tolerance", "10³ / (error(tol 1e-6) / error(tol 1e-10)); ≤ 1 when the error follows the tolerance",
            "embedded error control (Dormand & Prince 1980)", 1, 1e3 / ratio, steps, clock.Elapsed.TotalMilliseconds, $"error ratio {ratio:E3}");
    }

    private IEnumerable<ValidationCase> Drift(SceneSnapshot lens, List<PlotSeries> series)
    {
        FieldSystem field = lens.FieldSystem;
        var clock = Stopwatch.StartNew();
        double verletShort = DriftAlong<StormerVerlet<GrinState>>(field, 0.05, 3, false, null, series);
        double verletLong = DriftAlong<StormerVerlet<GrinState>>(field, 0.05, 60, false, "Verlet h = 0.05", series);
        double rk4Long = DriftAlong<RungeKutta4<GrinState>>(field, 0.2, 60, false, "RK4 h = 0.2", series);
        double projected = DriftAlong<RungeKutta4<GrinState>>(field, 0.2, 60, true, "RK4 h = 0.2, projected", series);
        double rk4Short = DriftAlong<RungeKutta4<GrinState>>(field, 0.2, 3, false, null, series);
        double ms = clock.Elapsed.TotalMilliseconds;
        // Symplectic: the constraint H = (|p|² − n²)/2 oscillates but does not grow. Over 20× the path, its
        // maximum may rise only by the few extra oscillation peaks sampled (2× allows for that).
        yield return new ValidationCase(Name, "drift-bounded-verlet", "max drift over 60 units / max drift over 3 units (Verlet, h = 0.05)",
            "symplectic integrators keep the Hamiltonian constraint bounded (no secular drift)", 2, verletLong / verletShort, 0, ms,
            $"Verlet drift {verletShort:E2} (3 units) → {verletLong:E2} (60 units); RK4 {rk4Short:E2} → {rk4Long:E2}");
        // With projection every step starts on |p| = n, so the largest drift is one step's error, not the accumulated one.
        yield return new ValidationCase(Name, "drift-projection", "max drift with projection / max drift without (RK4, h = 0.2, 60 units)",
            "null-constraint projection (IConstraintProjector analogue for GRIN): resets the drift every step", 0.5, projected / rk4Long, 0, ms,
            $"unprojected {rk4Long:E2} → projected (one-step) {projected:E2}");
    }

    private static double DriftAlong<TIntegrator>(FieldSystem field, double h, double length, bool project, string? label, List<PlotSeries> series)
        where TIntegrator : struct, IIntegrator<GrinState>
    {
        var system = new GrinRaySystem<FieldSystem>(field);
        TIntegrator integrator = default;
        var y = new GrinState(Start, Direction * field.IndexAt(Start, out _), 0);
        var points = new List<(double, double)>();
        double worst = 0;
        while (y.S < length)
        {
            y = integrator.Step(ref system, in y, h / y.P.Length(), 1e-10, 1e-10, out _);
            double n = field.IndexAt(y.X, out _), p = y.P.Length();
            double drift = Math.Abs(p - n) / n;
            if (project) y.P *= n / p;
            worst = Math.Max(worst, drift);
            points.Add((y.S, Math.Max(drift, 1e-17)));
        }
        if (label is not null) series.Add(new PlotSeries(label, points));
        return worst;
    }
}
