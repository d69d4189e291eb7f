using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;

namespace XPrimeRay.SceneHost.Validation.KerrObservers;

/// <summary>Which of the renderer's Kerr charts a scene position and its vectors live in (scene type `Kerr` or `KerrBL`).</summary>
public enum KerrChartKind : byte
{
    /// <summary>Ingoing Kerr–Schild (t̃, x, y, z), scene type `Kerr`: x + iy = (r + ia) sinθ e^{iφ̃}, z = r cosθ.</summary>
    KerrSchild = 0,
    /// <summary>Boyer–Lindquist t with X = r(sinθ cosφ, sinθ sinφ, cosθ), scene type `KerrBL`.</summary>
    CartesianBoyerLindquist = 1,
}

/// <summary>
/// The oracle's own maps from a chart's scene point and chart vectors to Boyer–Lindquist (t, r, θ, φ), written from the
/// coordinate definitions alone (no code shared with the renderer's metric structs or ChartMap).
/// </summary>
/// <remarks>
/// Kerr–Schild (ingoing): t̃ = t + τ(r), φ̃ = φ + ψ(r) with dτ/dr = 2Mr/Δ, dψ/dr = a/Δ; only derivatives of τ and ψ enter the
/// vector map, and φ's origin is irrelevant (axisymmetry), so φ is taken as φ̃. BL r of a Kerr–Schild point solves
/// (x² + y²)/(r² + a²) + z²/r² = 1: r² = ½(w + √(w² + 4a²z²)), w = |x|² − a².
/// </remarks>
public readonly struct KerrChart(KerrChartKind kind, double mass, double spin)
{
    public KerrChartKind Kind { get; } = kind;
    public double Mass { get; } = mass;
    public double Spin { get; } = spin;

    /// <summary>BL (r, θ, φ) of a scene (chart) point.</summary>
    public (double R, double Theta, double Phi) BoyerLindquist(Double3 p)
    {
        if (Kind == KerrChartKind.CartesianBoyerLindquist)
        {
            double rr = p.Length();
            return (rr, Math.Acos(Math.Clamp(p.Z / rr, -1, 1)), Math.Atan2(p.Y, p.X));
        }
        double a2 = Spin * Spin, w = p.LengthSquared() - a2;
        double r = Math.Sqrt(0.5 * (w + Math.Sqrt(w * w + 4 * a2 * p.Z * p.Z)));
        return (r, Math.Acos(Math.Clamp(p.Z / r, -1, 1)), Math.Atan2(p.Y, p.X) - Math.Atan2(Spin, r));
    }

    /// <summary>J[μ, ν] = ∂x_chart^μ/∂x_BL^ν at the BL point (r, θ, φ) (φ as returned by <see cref="BoyerLindquist"/>).</summary>
    public double[,] Jacobian(double r, double theta, double phi)
    {
        (double st, double ct) = Math.SinCos(theta);
        (double sp, double cp) = Math.SinCos(phi);
        if (Kind == KerrChartKind.CartesianBoyerLindquist)
            return new double[,]
            {
                { 1, 0, 0, 0 },
                { 0, st * cp, r * ct * cp, -r * st * sp },
                { 0, st * sp, r * ct * sp, r * st * cp },
                { 0, ct, -r * st, 0 },
            };
        double a = Spin, del = r * r - 2 * Mass * r + a * a, dpsi = a / del;
        double x = st * (r * cp - a * sp), y = st * (r * sp + a * cp);
        return new double[,]
        {
            { 1, 2 * Mass * r / del, 0, 0 },
            { 0, st * cp - y * dpsi, ct * (r * cp - a * sp), -y },
            { 0, st * sp + x * dpsi, ct * (r * sp + a * cp), x },
            { 0, ct, -r * st, 0 },
        };
    }

    /// <summary>BL components of the chart vector with components <paramref name="v"/> (t, x, y, z): J⁻¹v.</summary>
    public static double[] ToBoyerLindquist(double[,] jacobian, double[] v) => Linear.Solve(jacobian, v);

    /// <summary>Chart components of a BL vector: J v.</summary>
    public static double[] FromBoyerLindquist(double[,] jacobian, double[] v)
    {
        double[] w = new double[4];
        for (int m = 0; m < 4; m++)
            for (int n = 0; n < 4; n++) w[m] += jacobian[m, n] * v[n];
        return w;
    }
}
