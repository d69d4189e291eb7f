using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Validation.Suites;

/// <summary>
/// The downward bridge (charter §7.3): a point mass previewed as a GRIN medium, n = 1 + 2M/r (weak field) or the
/// exact isotropic-Schwarzschild n(ρ) = (1 + M/2ρ)³/(1 − M/2ρ), against the full Tier-2 null geodesic of
/// isotropic Schwarzschild (Cartesian chart, the renderer's ExpressionMetric). Each ray starts at (−D, b, 0) along
/// +x in both; the comparison is at the plane the GRIN ray stopped in (the geodesic is located there by bisection
/// on its dense output): the direction angle difference, per b.
/// </summary>
public sealed class BridgeSuite : IValidationSuite
{
    private const double M = 1, D = 2000, Tol = 1e-11;
    private static readonly double[] ImpactParameters = [10, 20, 50, 100, 200, 500];

    public string Name => "bridge";
    public string Description => "Downward GRIN ⇄ GR bridge: point-mass effective index (weak field, exact isotropic) against Tier-2 geodesics, error vs b.";

    public SuiteResult Run()
    {
        var cases = new List<ValidationCase>();
        var weak = new List<(double, double)>();
        var iso = new List<(double, double)>();
        var metric = new ExpressionMetric(PointMassIndex.IsotropicMetricComponents(M));
        foreach (double b in ImpactParameters)
        {
            foreach (PointMassIndexModel model in new[] { PointMassIndexModel.IsotropicSchwarzschild, PointMassIndexModel.WeakField })
            {
                var clock = Stopwatch.StartNew();
                (Double3 grinEnd, Double3 grinDir, long grinSteps) = Grin(model, b);
                (double geoY, Double3 geoDir, long geoSteps) = Geodesic(metric, b, grinEnd.X);
                double error = Math.Abs(Math.Atan2(grinDir.Y, grinDir.X) - Math.Atan2(geoDir.Y, geoDir.X));
                double deflection = -Math.Atan2(geoDir.Y, geoDir.X);
                clock.Stop();
                bool exact = model == PointMassIndexModel.IsotropicSchwarzschild;
                (exact ? iso : weak).Add((b, Math.Max(error, 1e-16)));
                // Isotropic: the same null curves, so only integration error (both at 1e-11 over ~10³ steps) and the
                // GRIN stop located on a chord: 1e-8 rad (measured 1e-13 … 8e-12). Weak field: right to first order
                // only; the exact deflection's M²/b² coefficient is 15π/4, the weak index's π, so the error is
                // (11π/4)(M/b)² to leading order (over the finite [−D, D] a little less); the factor 1 + 5M/b allows
                // for the third order, which is 30 % of the total at b = 10 M (measured: 11.4 (M/b)² there, 8.8 at 500 M).
                double tolerance = exact ? 1e-8 : 11 * Math.PI / 4 * (M / b) * (M / b) * (1 + 5 * M / b);
                cases.Add(new ValidationCase(Name, $"{(exact ? "isotropic" : "weak-field")} index b = {b.ToString(CultureInfo.InvariantCulture)} M",
                    "Tier-2 null geodesic of isotropic Schwarzschild (same start, same exit plane)",
                    exact ? "conformal invariance of null geodesics: n = √(B/A) (Perlick 2000)" : "weak-field optics n = 1 − 2Φ (Schneider, Ehlers & Falco 1992)",
                    tolerance, error, grinSteps + geoSteps, clock.Elapsed.TotalMilliseconds,
                    $"direction difference {error:E3} rad; Tier-2 deflection over [−D, D] {deflection:E6} rad; y at exit {geoY:R} vs GRIN {grinEnd.Y:R}"));
            }
        }
        cases.Add(WeakDeflection(metric));
        return new SuiteResult(Name, cases,
            [new Plot("bridge-error", "Downward bridge: GRIN preview vs Tier-2 geodesic (D = 2000 M)", "b / M", "direction error (rad)", true, true,
                [new PlotSeries("n = 1 + 2M/r", weak), new PlotSeries("isotropic n(ρ)", iso)])], []);
    }

    /// <summary>
    /// The weak-field preview recovers 4M/b: over [−D, D] a straight ray at impact b is deflected to first order by
    /// (4M/b)·D/√(D² + b²); the relative remainder is the next order, (15π/16)(M/b) ≈ 3M/b, bounded by 4M/b.
    /// </summary>
    private ValidationCase WeakDeflection(ExpressionMetric metric)
    {
        const double b = 500;
        var clock = Stopwatch.StartNew();
        (_, Double3 dir, long steps) = Grin(PointMassIndexModel.WeakField, b);
        double alpha = -Math.Atan2(dir.Y, dir.X), first = 4 * M / b * D / Math.Sqrt(D * D + b * b);
        double relative = Math.Abs(alpha / first - 1);
        return new ValidationCase(Name, "weak-field index deflection 4M/b at b = 500 M", "(4M/b)·D/√(D² + b²)", "Einstein 1915; first-order lensing",
            4 * M / b, relative, steps, clock.Elapsed.TotalMilliseconds, $"α = {alpha:E6} rad, first order {first:E6} rad, relative {relative:E3}");
    }

    private static (Double3 End, Double3 Direction, long Steps) Grin(PointMassIndexModel model, double b)
    {
        SceneSnapshot snapshot = ValidationTracer.Snapshot(PointMassIndex.Field(model, M, 2 * D));
        TransportSettings settings = ValidationTracer.Settings(IntegratorKind.DOPRI5, 1, Tol, escapeRadius: 10 * D);
        var run = new ToPlane(new RayState3(new Double3(-D, b, 0), Double3.UnitX, 0), D);
        TransportSelector.Run(snapshot, settings, run);
        return (run.Result.Final.Position, run.Result.Final.Direction, run.Result.Steps);
    }

    private static (double Y, Double3 Direction, long Steps) Geodesic(ExpressionMetric metric, double b, double xEnd)
    {
        var s = new RayState4(new Vector4d(0, -D, b, 0), new Vector4d(1, 1, 0, 0));
        new NullProjector().Project(in metric, ref s);
        var system = new GeodesicSystem<ExpressionMetric>(metric);
        var integrator = new DormandPrince5<RayState4>();
        var controller = new AdaptiveStepController(1e-9, 50, Tol, Tol);
        double h = 1;
        for (long steps = 1; steps < 1_000_000; steps++)
        {
            RayState4 next = controller.Advance(ref integrator, ref system, in s, h, out AdaptiveStepReport report);
            h = report.NextStep;
            if (next.X[1] >= xEnd)
            {
                double lo = 0, hi = 1;
                for (int i = 0; i < 80; i++)
                {
                    double mid = 0.5 * (lo + hi);
                    if (integrator.Interpolate(mid).X[1] < xEnd) lo = mid; else hi = mid;
                }
                RayState4 at = integrator.Interpolate(0.5 * (lo + hi));
                return (at.X[2], new Double3(at.K[1], at.K[2], at.K[3]).Normalized(), steps);
            }
            s = next;
        }
        throw new InvalidOperationException("geodesic did not reach the exit plane");
    }

    /// <summary>Runs one ray and stops it at the first segment ending beyond x = <paramref name="xEnd"/>.</summary>
    private sealed class ToPlane(RayState3 start, double xEnd) : ITransportConsumer
    {
        public TransportResult Result;

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            var sink = new Sink(xEnd);
            Result = transport.Advance(start, ref sink);
        }

        private readonly struct Sink(double xEnd) : ISegmentSink
        {
            public bool Accept(in RaySeg segment) => segment.B.X < xEnd;
        }
    }
}
