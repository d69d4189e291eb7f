using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// Kerr (mass M, spin a along +z; Schwarzschild when a = 0) in Cartesian Kerr–Schild coordinates (t, x, y, z):
/// g_μν = η_μν + f l_μ l_ν with f = 2Mr³/(r⁴ + a²z²), l = (1, (rx + ay)/(r² + a²), (ry − ax)/(r² + a²), z/r),
/// where r is the Boyer–Lindquist radius, (x² + y²)/(r² + a²) + z²/r² = 1. l is null for η and g, so
/// g^μν = η^μν − f l^μ l^ν exactly. This is the ingoing form: regular across the future horizon and with no
/// pole singularity on the spin axis. Scene position = (x, y, z) (identity). Future-directed rays (k^t &gt; 0)
/// fall through the horizon; past-directed rays only approach it, so transports stop at <see cref="HorizonStop.Radius"/>.
/// ∂g is closed form from the gradients of r, f and l; Γ then follows from <see cref="GeodesicMath"/>, and the
/// geodesic acceleration uses the Kerr–Schild structure directly.
/// </summary>
public readonly struct KerrSchildMetric : IMetricField
{
    public readonly double Mass, Spin;
    private readonly double _horizon, _photonOrbit;

    /// <param name="mass">M &gt; 0.</param>
    /// <param name="spin">a with |a| ≤ M (angular momentum per unit mass, along +z).</param>
    public KerrSchildMetric(double mass, double spin)
    {
        if (!(mass > 0)) throw new ArgumentOutOfRangeException(nameof(mass), "mass must be > 0");
        if (!(Math.Abs(spin) <= mass)) throw new ArgumentOutOfRangeException(nameof(spin), "need |a| ≤ M (no naked singularity)");
        Mass = mass; Spin = spin;
        _horizon = mass + Math.Sqrt(Math.Max(0, mass * mass - spin * spin));
        _photonOrbit = HorizonStop.KerrProgradePhotonOrbit(mass, spin);
    }

    /// <summary>Schwarzschild in Cartesian Kerr–Schild (ingoing Eddington–Finkelstein) form: a = 0.</summary>
    public static KerrSchildMetric Schwarzschild(double mass) => new(mass, 0);

    public MetricChart Chart => MetricChart.Cartesian;

    /// <summary>r₊ = M + √(M² − a²).</summary>
    public double HorizonRadius => _horizon;

    /// <summary>The prograde circular photon orbit's Boyer–Lindquist radius (<see cref="HorizonStop"/>).</summary>
    public double PhotonOrbitRadius => _photonOrbit;

    /// <summary>The Boyer–Lindquist radius r of a Cartesian point (the oblate-spheroidal root).</summary>
    public double RadiusAt(double x, double y, double z)
    {
        double a2 = Spin * Spin;
        double w = x * x + y * y + z * z - a2;
        return Math.Sqrt(0.5 * (w + Math.Sqrt(w * w + 4 * a2 * z * z)));
    }

    /// <summary>BL r at or inside <see cref="HorizonStop.Radius"/>.</summary>
    public bool IsInsideHorizon(in Vector4d x, double margin) => RadiusAt(x[1], x[2], x[3]) <= HorizonStop.Radius(_horizon, _photonOrbit, margin);

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return new Double3(x[1], x[2], x[3]);
    }

    /// <summary>r, f and the covector l at x (no derivatives).</summary>
    private void Fields(in Vector4d p, out double f, out Vector4d l)
    {
        double x = p[1], y = p[2], z = p[3], a = Spin;
        double r = RadiusAt(x, y, z);
        double invS = 1 / (r * r + a * a);
        f = 2 * Mass * r * r * r / (r * r * r * r + a * a * z * z);
        l = new Vector4d(1, (r * x + a * y) * invS, (r * y - a * x) * invS, z / r);
    }

    public void Metric(in Vector4d x, out Metric4 g)
    {
        Fields(in x, out double f, out Vector4d l);
        double l1 = l[1], l2 = l[2], l3 = l[3];
        g = default;
        ref Packed10 c = ref g.C; // slots 00 01 02 03 11 12 13 22 23 33 (SymmetricIndex); l_t = 1
        c[0] = -1 + f; c[1] = f * l1; c[2] = f * l2; c[3] = f * l3;
        c[4] = 1 + f * l1 * l1; c[5] = f * l1 * l2; c[6] = f * l1 * l3;
        c[7] = 1 + f * l2 * l2; c[8] = f * l2 * l3; c[9] = 1 + f * l3 * l3;
    }

    public void InverseMetric(in Vector4d x, out Metric4 inverse)
    {
        Fields(in x, out double f, out Vector4d l);
        l[0] = -1; // l^μ = η^μν l_ν
        inverse = Metric4.Minkowski();
        for (int m = 0; m < 4; m++)
            for (int n = m; n < 4; n++) inverse[m, n] -= f * l[m] * l[n];
    }

    /// <summary>
    /// f, the spatial l_i and their spatial gradients at a point, as scalars (four divisions in all): the one
    /// computation behind both <see cref="MetricDerivatives"/> and the hot <see cref="GeodesicAcceleration"/>.
    /// Names: Fx = ∂_x f, Lxy = ∂_x l_y and so on; l_t = 1 and nothing depends on t.
    /// </summary>
    private struct Pieces
    {
        public double F, L1, L2, L3, Fx, Fy, Fz, Lxx, Lxy, Lxz, Lyx, Lyy, Lyz, Lzx, Lzy, Lzz;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private void PiecesAt(in Vector4d p, out Pieces q)
    {
        double x = p[1], y = p[2], z = p[3], a = Spin, a2 = Spin * Spin, M = Mass;
        double w = x * x + y * y + z * z - a2;
        double d = Math.Sqrt(w * w + 4 * a2 * z * z); // = 2r² − w
        double r = Math.Sqrt(0.5 * (w + d));
        double r2 = r * r, s = r2 + a2, n = r2 * r2 + a2 * z * z;
        double invS = 1 / s, invR = 1 / r, invD = 1 / d, invN = 1 / n;
        q.F = 2 * M * r2 * r * invN;
        q.L1 = (r * x + a * y) * invS; q.L2 = (r * y - a * x) * invS; q.L3 = z * invR;
        // ∇r from differentiating r⁴ − w r² − a²z² = 0.
        double drx = r * x * invD, dry = r * y * invD, drz = z * s * invR * invD;
        // ∂f = 2M r² [(3a²z² − r⁴) ∂r − 2a² r z ∂z] / n².
        double fc = 2 * M * r2 * invN * invN, fr = fc * (3 * a2 * z * z - r2 * r2);
        q.Fx = fr * drx; q.Fy = fr * dry; q.Fz = fr * drz - fc * 2 * a2 * r * z;
        // ∂_j l_x = (x ∂_j r + r δ_jx + a δ_jy − 2r l_x ∂_j r)/s, ∂_j l_y likewise, ∂_j l_z = δ_jz/r − z ∂_j r/r².
        double cx = (x - 2 * r * q.L1) * invS, cy = (y - 2 * r * q.L2) * invS, cz = -z * invR * invR;
        double rs = r * invS, As = a * invS;
        q.Lxx = cx * drx + rs; q.Lxy = cy * drx - As; q.Lxz = cz * drx;
        q.Lyx = cx * dry + As; q.Lyy = cy * dry + rs; q.Lyz = cz * dry;
        q.Lzx = cx * drz; q.Lzy = cy * drz; q.Lzz = cz * drz + invR;
    }

    public void MetricDerivatives(in Vector4d p, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        PiecesAt(in p, out Pieces q);
        double f = q.F;
        var l = new Vector4d(1, q.L1, q.L2, q.L3);
        var df = new Vector4d(0, q.Fx, q.Fy, q.Fz);
        var dlx = new Vector4d(0, q.Lxx, q.Lxy, q.Lxz);
        var dly = new Vector4d(0, q.Lyx, q.Lyy, q.Lyz);
        var dlz = new Vector4d(0, q.Lzx, q.Lzy, q.Lzz);
        g = Metric4.Minkowski();
        inverse = Metric4.Minkowski();
        dg = default;
        for (int m = 0; m < 4; m++)
            for (int k = m; k < 4; k++)
            {
                double ll = l[m] * l[k];
                g[m, k] += f * ll;
                inverse[m, k] -= f * ll * (m == 0 ? -1 : 1) * (k == 0 ? -1 : 1);
            }

        for (int j = 1; j < 4; j++)
        {
            Vector4d dl = j == 1 ? dlx : j == 2 ? dly : dlz;
            for (int m = 0; m < 4; m++)
                for (int k = m; k < 4; k++)
                    dg[j, m, k] = df[j] * l[m] * l[k] + f * (dl[m] * l[k] + l[m] * dl[k]);
        }
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma)
    {
        MetricDerivatives(in x, out _, out Metric4 inverse, out MetricDerivative4 dg);
        GeodesicMath.Christoffel(in inverse, in dg, out gamma);
    }

    /// <summary>
    /// −Γ^μ_αβ k^α k^β from the Kerr–Schild structure without forming ∂g: with σ = l·k, D = k^α∂_α,
    /// Γ_νkk = D(f l_ν σ) − ½ ∂_ν(f σ²) at fixed k = (Df)l_νσ + f(Dl_ν)σ + f l_ν(k·Dl) − ½(∂_ν f)σ² − fσ(∂_ν l·k),
    /// raised with g^μν = η^μν − f l^μ l^ν (about a fifth of the generic contraction's work).
    /// </summary>
    public Vector4d GeodesicAcceleration(in Vector4d p, in Vector4d k)
    {
        PiecesAt(in p, out Pieces q);
        double f = q.F, l1 = q.L1, l2 = q.L2, l3 = q.L3, fx = q.Fx, fy = q.Fy, fz = q.Fz;
        double lxx = q.Lxx, lxy = q.Lxy, lxz = q.Lxz, lyx = q.Lyx, lyy = q.Lyy, lyz = q.Lyz, lzx = q.Lzx, lzy = q.Lzy, lzz = q.Lzz;

        double kx = k[1], ky = k[2], kz = k[3];
        double sigma = k[0] + l1 * kx + l2 * ky + l3 * kz;
        double dF = kx * fx + ky * fy + kz * fz;
        double dl1 = kx * lxx + ky * lyx + kz * lzx, dl2 = kx * lxy + ky * lyy + kz * lzy, dl3 = kx * lxz + ky * lyz + kz * lzz;
        double kDl = kx * dl1 + ky * dl2 + kz * dl3;
        double gx = lxx * kx + lxy * ky + lxz * kz, gy = lyx * kx + lyy * ky + lyz * kz, gz = lzx * kx + lzy * ky + lzz * kz;
        // a_t = (Df)σ + f(k·Dl); a_i = l_i a_t + fσ(Dl_i − ∂_i l·k) − ½σ² ∂_i f.
        double at = dF * sigma + f * kDl, fs = f * sigma, hs2 = 0.5 * sigma * sigma;
        double ax = l1 * at + fs * (dl1 - gx) - hs2 * fx;
        double ay = l2 * at + fs * (dl2 - gy) - hs2 * fy;
        double az = l3 * at + fs * (dl3 - gz) - hs2 * fz;
        // Raise with g^μν = η^μν − f l^μ l^ν, l^μ = (−1, l_x, l_y, l_z), and negate.
        double la = -at + l1 * ax + l2 * ay + l3 * az;
        return new Vector4d(at - f * la, f * l1 * la - ax, f * l2 * la - ay, f * l3 * la - az);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, -x[2], x[1], 0);
    public double OrbitalRadius(in Vector4d x) => RadiusAt(x[1], x[2], x[3]);
    /// <summary>0: never treated as flat (vacuum shortcuts are for Gordon media).</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    public double KeplerianAngularVelocity(double r) => Math.Sqrt(Mass) / (r * Math.Sqrt(r) + Spin * Math.Sqrt(Mass));

    /// <summary>Not a spherical-type chart: the scene position is (x, y, z) itself.</summary>
    /// <remarks>All three bounds are NaN (the envelope never asks a Cartesian chart; were it to, the NaN bound would end the ray as a
    /// numerical failure). Not an exception, so GPU kernels, which cannot throw, compile the shared envelope code.</remarks>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        radius = slope = bend = double.NaN;
}
