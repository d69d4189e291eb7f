using System;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>Test-side integration driver, quadrature and special functions (independent of the code under test).</summary>
internal static class GeodesicTestKit
{
    /// <summary>
    /// Integrates the geodesic with DOPRI5 (abs = rel = tol) until <paramref name="stop"/> holds at a step end;
    /// <paramref name="onStep"/> sees every accepted state. If <paramref name="eventValue"/> is given, the
    /// final state is located inside the last step (dense output, bisection) where it crosses zero.
    /// </summary>
    public static RayState4 Integrate<TMetric>(TMetric metric, RayState4 start, double tol, Func<RayState4, bool> stop,
        out int steps, Action<RayState4>? onStep = null, Func<RayState4, double>? eventValue = null,
        int maxSteps = 200_000, double maxStep = 1e4)
        where TMetric : struct, IMetricField =>
        Integrate<TMetric, DormandPrince5<RayState4>>(metric, start, tol, stop, out steps, onStep, eventValue, maxSteps, maxStep, 1e-2);

    /// <summary>As above with any integrator; methods without an error estimate keep the fixed step <paramref name="firstStep"/>.</summary>
    public static RayState4 Integrate<TMetric, TIntegrator>(TMetric metric, RayState4 start, double tol, Func<RayState4, bool> stop,
        out int steps, Action<RayState4>? onStep, Func<RayState4, double>? eventValue, int maxSteps, double maxStep, double firstStep)
        where TMetric : struct, IMetricField
        where TIntegrator : struct, IIntegrator<RayState4>
    {
        var system = new GeodesicSystem<TMetric>(metric);
        var integrator = new TIntegrator();
        var controller = new AdaptiveStepController(1e-9, maxStep, tol, tol);
        RayState4 y = start;
        double h = firstStep;
        for (steps = 0; steps < maxSteps; steps++)
        {
            RayState4 next = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
            h = report.NextStep;
            if (!next.IsFinite()) throw new InvalidOperationException("non-finite state");
            if (stop(next))
            {
                if (eventValue is null) { onStep?.Invoke(next); return next; }
                double lo = 0, hi = 1, fLo = eventValue(y);
                for (int i = 0; i < 80; i++)
                {
                    double mid = 0.5 * (lo + hi);
                    double fMid = eventValue(integrator.Interpolate(mid));
                    if (Math.Sign(fMid) == Math.Sign(fLo)) { lo = mid; fLo = fMid; } else hi = mid;
                }
                RayState4 located = integrator.Interpolate(0.5 * (lo + hi));
                onStep?.Invoke(located);
                return located;
            }
            onStep?.Invoke(next);
            y = next;
        }
        throw new InvalidOperationException("ran out of steps");
    }

    /// <summary>Adaptive Simpson with Richardson correction on [a, b] to absolute tolerance eps.</summary>
    public static double Integrate(Func<double, double> f, double a, double b, double eps)
    {
        double fa = f(a), fb = f(b), fm = f(0.5 * (a + b));
        return Simpson(f, a, b, fa, fm, fb, (b - a) / 6 * (fa + 4 * fm + fb), eps, 60);
    }

    private static double Simpson(Func<double, double> f, double a, double b, double fa, double fm, double fb,
        double whole, double eps, int depth)
    {
        double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
        double flm = f(lm), frm = f(rm);
        double left = (m - a) / 6 * (fa + 4 * flm + fm), right = (b - m) / 6 * (fm + 4 * frm + fb);
        double delta = left + right - whole;
        if (depth <= 0 || Math.Abs(delta) <= 15 * eps) return left + right + delta / 15;
        return Simpson(f, a, m, fa, flm, fm, left, 0.5 * eps, depth - 1) + Simpson(f, m, b, fm, frm, fb, right, 0.5 * eps, depth - 1);
    }

    /// <summary>Complete elliptic integral K(k) = π / (2·AGM(1, √(1 − k²))).</summary>
    public static double EllipticK(double k)
    {
        double a = 1, b = Math.Sqrt(1 - k * k);
        for (int i = 0; i < 60 && Math.Abs(a - b) > 1e-16 * a; i++) (a, b) = (0.5 * (a + b), Math.Sqrt(a * b));
        return Math.PI / (2 * a);
    }

    /// <summary>Incomplete F(ψ, k) = ∫₀^ψ dθ/√(1 − k² sin²θ) by quadrature.</summary>
    public static double EllipticF(double psi, double k) =>
        Integrate(t => 1 / Math.Sqrt(1 - k * k * Math.Sin(t) * Math.Sin(t)), 0, psi, 1e-15);

    /// <summary>Smaller positive root of ax² + bx + c with a &lt; 0 &lt; c product (one positive root).</summary>
    public static double PositiveRoot(double a, double b, double c)
    {
        double disc = Math.Sqrt(b * b - 4 * a * c);
        double r1 = (-b + disc) / (2 * a), r2 = (-b - disc) / (2 * a);
        return r1 > 0 ? r1 : r2;
    }
}
