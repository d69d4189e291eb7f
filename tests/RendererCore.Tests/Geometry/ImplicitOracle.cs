using System;

namespace XPrimeRay.RendererCore.Tests.Geometry;

/// <summary>
/// Root finding that knows nothing about the closed forms: it only evaluates the implicit function
/// g(t) = F(origin + t·delta) along the segment.
/// </summary>
internal static class ImplicitOracle
{
    /// <summary>Outcome of a first-crossing search; <see cref="Margin"/> says how clear-cut the hit/miss decision is.</summary>
    public readonly record struct Crossing(bool Hit, double T, bool StartsInside, double Margin);

    /// <summary>
    /// First t ∈ [lo, hi] with g(t) = 0 for a g that is convex in t (true for the sphere and the box, whose
    /// implicit functions are convex in space). Convexity makes {g &lt; 0} an interval, so golden-section
    /// search for the minimum followed by bisection finds the crossing without sampling gaps.
    /// </summary>
    public static Crossing FirstCrossingConvex(Func<double, double> g, double lo, double hi)
    {
        double g0 = g(lo);
        if (g0 < 0)
        {
            double gEnd = g(hi);
            if (gEnd < 0) return new Crossing(false, double.NaN, true, Math.Min(-g0, -gEnd));
            return new Crossing(true, Bisect(g, lo, hi), true, Math.Min(-g0, gEnd));
        }

        double a = lo, b = hi;
        const double invPhi = 0.6180339887498949;
        for (int i = 0; i < 200 && b - a > 1e-15 * (1 + Math.Abs(a)); i++)
        {
            double c = b - invPhi * (b - a), d = a + invPhi * (b - a);
            if (g(c) <= g(d)) b = d; else a = c;
        }
        double tm = 0.5 * (a + b);
        double gm = Math.Min(g(tm), g0);
        if (gm > 0) return new Crossing(false, double.NaN, false, gm);
        return new Crossing(true, g0 == 0 ? lo : Bisect(g, lo, tm), false, Math.Min(-gm, g0));
    }

    /// <summary>Bisection for a sign change between lo and hi (g(lo) and g(hi) of opposite sign or zero at hi).</summary>
    public static double Bisect(Func<double, double> g, double lo, double hi)
    {
        bool loNegative = g(lo) < 0;
        for (int i = 0; i < 200; i++)
        {
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) break;
            if ((g(mid) < 0) == loNegative) lo = mid; else hi = mid;
        }
        return hi;
    }

    /// <summary>Central-difference derivative, to judge how well conditioned a root is.</summary>
    public static double Slope(Func<double, double> g, double t, double h = 1e-6) => (g(t + h) - g(t - h)) / (2 * h);
}
