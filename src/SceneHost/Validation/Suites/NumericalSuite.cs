using System;
using System.Collections.Generic;
using System.Diagnostics;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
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
        cases.AddRange(Drift(driftSeries));
        return new SuiteResult(Name, cases,
        [
            new Plot("convergence", "Error at arc length 3 against step size (fish-eye, exact circle)", "step h", "|x − x_exact|", true, true, orderSeries),
            new Plot("tolerance", "DOPRI5 error against tolerance", "tolerance", "|x − x_exact|", true, true, tolSeries),
            new Plot("drift", "Constraint drift | |p| − n | / n along a Luneburg ray", "arc length", "drift", false, true, driftSeries),
        ], []);
    }

    /// <summary>Exact position at arc length s on the fish-eye ray from <see cref="Start"/> (a circle of power −R² about the lens centre).</summary>
    private static Double3 Exact(double s)
    {
        Double3 normal = Double3.Cross(Start, Direction).Normalized();
        Double3 m = Double3.Cross(normal, Direction);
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

    private IEnumerable<ValidationCase> Drift(List<PlotSeries> series)
    {
        var snapshot = ValidationTracer.Snapshot(new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 1 });
        FieldSystem field = snapshot.FieldSystem;
        var start = new Double3(0.35, 0.2, -0.9);
        double rk4 = DriftAlong<RungeKutta4<GrinState>>(field, start, 0.05, false, "RK4 h = 0.05", series);
        double verlet = DriftAlong<StormerVerlet<GrinState>>(field, start, 0.05, false, "Verlet h = 0.05", series);
        double projected = DriftAlong<RungeKutta4<GrinState>>(field, start, 0.05, true, "RK4 h = 0.05, projected", series);
        yield return new ValidationCase(Name, "drift-bounded-verlet", "largest | |p| − n | / n along the ray (symplectic: bounded, O(h²))",
            "Hamiltonian H = (|p|² − n²)/2 = 0 is a first integral", 1e-2, verlet, 0, 0, $"RK4 {rk4:E2}, Verlet {verlet:E2}");
        yield return new ValidationCase(Name, "drift-projection", "largest drift after projecting p onto |p| = n every step",
            "projection is exact up to rounding (a few ulps)", 1e-14, projected, 0, 0, $"unprojected RK4 {rk4:E2} → projected {projected:E2}");
    }

    private static double DriftAlong<TIntegrator>(FieldSystem field, Double3 start, double h, bool project, string label, List<PlotSeries> series)
        where TIntegrator : struct, IIntegrator<GrinState>
    {
        var system = new GrinRaySystem<FieldSystem>(field);
        TIntegrator integrator = default;
        double n0 = field.IndexAt(start, out _);
        var y = new GrinState(start, Double3.UnitZ * n0, 0);
        var points = new List<(double, double)>();
        double worst = 0;
        while (y.X.Length() < 1 && y.S < 10)
        {
            y = integrator.Step(ref system, in y, h / y.P.Length(), 1e-10, 1e-10, out _);
            double n = field.IndexAt(y.X, out _), p = y.P.Length();
            double drift = Math.Abs(p - n) / n;
            if (project) y.P *= n / p;
            worst = Math.Max(worst, drift);
            points.Add((y.S, Math.Max(drift, 1e-17)));
        }
        series.Add(new PlotSeries(label, points));
        return worst;
    }
}
