using System;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Tests.Relativity;

/// <summary>
/// The exact maps between Kerr's charts, written independently of the metric structs (test oracle): spherical
/// Boyer–Lindquist (t, r, θ, φ), its Cartesian form (t, r sinθ cosφ, r sinθ sinφ, r cosθ) and ingoing Kerr–Schild.
/// </summary>
/// <remarks>
/// Kerr–Schild (as <see cref="Metrics.KerrSchildMetric"/> uses it; ChartComparisonTests pulls g_KS back to g_BL with it):
/// T = t + τ(r), φ̃ = φ + ψ(r), x + iy = (r + ia) sinθ e^{iφ̃}, z = r cosθ, with Δ = (r − r₊)(r − r₋), dτ/dr = 2Mr/Δ,
/// dψ/dr = a/Δ: τ = 2M/(r₊ − r₋)·[r₊ ln(r − r₊) − r₋ ln(r − r₋)], ψ = a/(r₊ − r₋)·ln((r − r₊)/(r − r₋)) (ψ → 0 far out).
/// </remarks>
internal sealed class KerrChartMap(double mass, double spin)
{
    public readonly double M = mass, A = spin;
    private readonly double _rp = mass + Math.Sqrt(mass * mass - spin * spin), _rm = mass - Math.Sqrt(mass * mass - spin * spin);

    public double Tau(double r) => 2 * M / (_rp - _rm) * (_rp * Math.Log(r - _rp) - _rm * Math.Log(r - _rm));
    public double Psi(double r) => A / (_rp - _rm) * Math.Log((r - _rp) / (r - _rm));

    /// <summary>Kerr–Schild point of the BL point b = (t, r, θ, φ).</summary>
    public Vector4d ToKerrSchild(in Vector4d b)
    {
        double r = b[1], ph = b[3] + Psi(r);
        (double st, double ct) = Math.SinCos(b[2]);
        (double sp, double cp) = Math.SinCos(ph);
        return new Vector4d(b[0] + Tau(r), st * (r * cp - A * sp), st * (r * sp + A * cp), r * ct);
    }

    /// <summary>J[μ, ν] = ∂x_KS^μ/∂x_BL^ν at the BL point b.</summary>
    public double[,] KerrSchildJacobian(in Vector4d b)
    {
        double r = b[1], ph = b[3] + Psi(r), del = r * r - 2 * M * r + A * A, dpsi = A / del;
        (double st, double ct) = Math.SinCos(b[2]);
        (double sp, double cp) = Math.SinCos(ph);
        double x = st * (r * cp - A * sp), y = st * (r * sp + A * cp);
        return new double[,]
        {
            { 1, 2 * M * r / del, 0, 0 },
            { 0, st * cp - y * dpsi, ct * (r * cp - A * sp), -y },
            { 0, st * sp + x * dpsi, ct * (r * sp + A * cp), x },
            { 0, ct, -r * st, 0 },
        };
    }

    /// <summary>Cartesian BL point of the spherical BL point b.</summary>
    public static Vector4d ToCartesian(in Vector4d b)
    {
        (double st, double ct) = Math.SinCos(b[2]);
        (double sp, double cp) = Math.SinCos(b[3]);
        return new Vector4d(b[0], b[1] * st * cp, b[1] * st * sp, b[1] * ct);
    }

    /// <summary>Spherical BL point (t, r, θ, φ) of a Cartesian BL point.</summary>
    public static Vector4d ToSpherical(in Vector4d x)
    {
        double r = Math.Sqrt(x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
        return new Vector4d(x[0], r, Math.Acos(x[3] / r), Math.Atan2(x[2], x[1]));
    }

    /// <summary>J[μ, ν] = ∂x_Cart^μ/∂x_BL^ν at the spherical BL point b.</summary>
    public static double[,] CartesianJacobian(in Vector4d b)
    {
        double r = b[1];
        (double st, double ct) = Math.SinCos(b[2]);
        (double sp, double cp) = Math.SinCos(b[3]);
        return new double[,]
        {
            { 1, 0, 0, 0 },
            { 0, st * cp, r * ct * cp, -r * st * sp },
            { 0, st * sp, r * ct * sp, r * st * cp },
            { 0, ct, -r * st, 0 },
        };
    }

    public static Vector4d Apply(double[,] j, in Vector4d v)
    {
        Vector4d w = default;
        for (int m = 0; m < 4; m++)
            for (int n = 0; n < 4; n++) w[m] += j[m, n] * v[n];
        return w;
    }

    /// <summary>Solves J w = v (Gaussian elimination with partial pivoting): a vector's components back through J.</summary>
    public static Vector4d Solve(double[,] j, in Vector4d v)
    {
        double[,] m = new double[4, 5];
        for (int i = 0; i < 4; i++) { for (int k = 0; k < 4; k++) m[i, k] = j[i, k]; m[i, 4] = v[i]; }
        for (int c = 0; c < 4; c++)
        {
            int p = c;
            for (int i = c + 1; i < 4; i++) if (Math.Abs(m[i, c]) > Math.Abs(m[p, c])) p = i;
            for (int k = 0; k < 5; k++) (m[c, k], m[p, k]) = (m[p, k], m[c, k]);
            for (int i = 0; i < 4; i++)
            {
                if (i == c) continue;
                double f = m[i, c] / m[c, c];
                for (int k = c; k < 5; k++) m[i, k] -= f * m[c, k];
            }
        }
        return new Vector4d(m[0, 4] / m[0, 0], m[1, 4] / m[1, 1], m[2, 4] / m[2, 2], m[3, 4] / m[3, 3]);
    }
}
