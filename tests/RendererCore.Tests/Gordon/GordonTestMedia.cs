using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>
/// A slab of index n₀ between x₁ and x₂ with smooth tanh walls of width w:
/// n(x) = 1 + (n₀ − 1)·½[tanh((x − x₁)/w) − tanh((x − x₂)/w)]. Deep inside (|x − x_i| ≫ w) n = n₀ to rounding.
/// </summary>
internal readonly struct SlabIndex(double n0, double x1, double x2, double w) : IRefractiveIndexField
{
    public double IndexAt(Double3 p, out Double3 gradient)
    {
        double t1 = Math.Tanh((p.X - x1) / w), t2 = Math.Tanh((p.X - x2) / w);
        double s = 0.5 * (t1 - t2), ds = 0.5 * ((1 - t1 * t1) - (1 - t2 * t2)) / w;
        gradient = new Double3((n0 - 1) * ds, 0, 0);
        return 1 + (n0 - 1) * s;
    }
}

/// <summary>A smooth 3-D bump n = 1 + a·exp(−|x − c|²/s²) (derivative tests need every gradient component).</summary>
internal readonly struct BumpIndex(double a, Double3 c, double s) : IRefractiveIndexField
{
    public double IndexAt(Double3 p, out Double3 gradient)
    {
        Double3 d = p - c;
        double e = a * Math.Exp(-d.LengthSquared() / (s * s));
        gradient = d * (-2 * e / (s * s));
        return 1 + e;
    }
}
