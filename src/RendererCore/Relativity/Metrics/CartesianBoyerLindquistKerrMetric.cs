using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// Kerr in Boyer–Lindquist time t with the Cartesian spatial coordinates of BL's spherical (r, θ, φ):
/// X = r sinθ cosφ, Y = r sinθ sinφ, Z = r cosθ, so r = |X| and the scene position is X itself (the same embedding as
/// <see cref="BoyerLindquistKerrMetric"/>). This is the chart `KerrBL` scenes and traces integrate in: the same events,
/// time slicing and constants of motion as spherical BL, without its coordinate singularity on the spin axis, so rays that
/// pass over a pole (every ray with L_z ≈ 0 does) are integrated like any other. Singular at the horizon (Δ = 0), as BL is.
/// </summary>
/// <remarks>
/// With n = X/r, c = cosθ = Z/r and w = (−Y, X, 0) = ∂_φ (so sin²θ dφ = w·dX/r² and r²dΩ² = |dX|² − dr²), BL's line element
/// becomes, exactly and smoothly on the axis,
/// g_tt = −(1 − f), g_ti = G w_i, g_ij = A δ_ij + C n_i n_j + D w_i w_j, with Σ = r² + a²c², Δ = r² − 2Mr + a², f = 2Mr/Σ,
/// G = −af/r², A = Σ/r², C = A(2Mr − a²)/Δ, D = a²(1 + f)/r⁴;
/// and its inverse, from BL's g^μν pushed forward by ∂_r = n·∂, ∂_θ = r θ̂·∂, ∂_φ = w·∂:
/// g^tt = −[(r² + a²)² − a²Δ sin²θ]/(ΣΔ), g^ti = −(af/Δ) w^i, g^ij = (r²/Σ) δ^ij + ((Δ − r²)/Σ) n^i n^j − (a²/(ΣΔ)) w^i w^j.
/// (The w w coefficients come from g_φφ − Σ sin²θ = a² sin⁴θ (1 + f) and g^φφ − 1/(Σ sin²θ) = −a²/(ΣΔ): both lose their
/// 1/sin²θ.) ∂g is closed form from the scalars' (r, c) partials and ∂_k n_i = (δ_ik − n_i n_k)/r, ∂_k c = (δ_kz − c n_k)/r;
/// Γ follows from <see cref="GeodesicMath"/>, and the geodesic right-hand side uses the structure directly.
/// </remarks>
public readonly struct CartesianBoyerLindquistKerrMetric : IMetricField
{
    public readonly double Mass, Spin;
    private readonly double _horizon, _photonOrbit;

    public CartesianBoyerLindquistKerrMetric(double mass, double spin)
    {
        if (!(mass > 0)) throw new ArgumentOutOfRangeException(nameof(mass), "mass must be > 0");
        if (!(Math.Abs(spin) <= mass)) throw new ArgumentOutOfRangeException(nameof(spin), "need |a| ≤ M");
        Mass = mass; Spin = spin;
        _horizon = mass + Math.Sqrt(Math.Max(0, mass * mass - spin * spin));
        _photonOrbit = HorizonStop.KerrProgradePhotonOrbit(mass, spin);
    }

    public MetricChart Chart => MetricChart.Cartesian;
    public double HorizonRadius => _horizon;

    /// <summary>The Boyer–Lindquist radius of a chart point: its Euclidean length.</summary>
    public static double RadiusAt(in Vector4d x) => Math.Sqrt(x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);

    /// <summary>r at or inside <see cref="HorizonStop.Radius"/>.</summary>
    public bool IsInsideHorizon(in Vector4d x, double margin) => RadiusAt(in x) <= HorizonStop.Radius(_horizon, _photonOrbit, margin);

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return new Double3(x[1], x[2], x[3]);
    }

    /// <summary>The scalars of the remarks at one point (and r, c, n).</summary>
    private readonly struct Scalars
    {
        public readonly double R, Cos, Sigma, Delta, F, G, A, C, D;
        public readonly Double3 N;

        public Scalars(in Vector4d x, double m, double a)
        {
            R = RadiusAt(in x);
            double inv = 1 / R;
            N = new Double3(x[1] * inv, x[2] * inv, x[3] * inv);
            Cos = N.Z;
            double r2 = R * R, a2 = a * a;
            Sigma = r2 + a2 * Cos * Cos;
            Delta = r2 - 2 * m * R + a2;
            F = 2 * m * R / Sigma;
            G = -a * F / r2;
            A = Sigma / r2;
            C = A * (2 * m * R - a2) / Delta;
            D = a2 * (1 + F) / (r2 * r2);
        }
    }

    public void Metric(in Vector4d x, out Metric4 g)
    {
        var s = new Scalars(in x, Mass, Spin);
        Lower(in s, x[1], x[2], out g);
    }

    private static void Lower(in Scalars s, double X, double Y, out Metric4 g)
    {
        double wx = -Y, wy = X;
        Double3 n = s.N;
        g = default;
        ref Packed10 c = ref g.C; // slots 00 01 02 03 11 12 13 22 23 33 (SymmetricIndex)
        c[0] = -(1 - s.F); c[1] = s.G * wx; c[2] = s.G * wy; c[3] = 0;
        c[4] = s.A + s.C * n.X * n.X + s.D * wx * wx;
        c[5] = s.C * n.X * n.Y + s.D * wx * wy;
        c[6] = s.C * n.X * n.Z;
        c[7] = s.A + s.C * n.Y * n.Y + s.D * wy * wy;
        c[8] = s.C * n.Y * n.Z;
        c[9] = s.A + s.C * n.Z * n.Z;
    }

    public void InverseMetric(in Vector4d x, out Metric4 inverse)
    {
        var s = new Scalars(in x, Mass, Spin);
        Raise(in s, x[1], x[2], Spin, out inverse);
    }

    private static void Raise(in Scalars s, double X, double Y, double a, out Metric4 inverse)
    {
        double r2 = s.R * s.R, a2 = a * a, sin2 = 1 - s.Cos * s.Cos, sd = s.Sigma * s.Delta;
        double p = r2 / s.Sigma, q = (s.Delta - r2) / s.Sigma, w2 = -a2 / sd, h = -a * s.F / s.Delta;
        double wx = -Y, wy = X;
        Double3 n = s.N;
        inverse = default;
        ref Packed10 c = ref inverse.C;
        c[0] = -((r2 + a2) * (r2 + a2) - a2 * s.Delta * sin2) / sd;
        c[1] = h * wx; c[2] = h * wy; c[3] = 0;
        c[4] = p + q * n.X * n.X + w2 * wx * wx;
        c[5] = q * n.X * n.Y + w2 * wx * wy;
        c[6] = q * n.X * n.Z;
        c[7] = p + q * n.Y * n.Y + w2 * wy * wy;
        c[8] = q * n.Y * n.Z;
        c[9] = p + q * n.Z * n.Z;
    }

    /// <summary>The (r, c) partials of the scalars f, G, A, C, D of the remarks.</summary>
    private readonly struct Partials
    {
        public readonly double FR, FC, GR, GC, AR, AC, CR, CC, DR, DC;

        public Partials(in Scalars s, double m, double a)
        {
            double r = s.R, c = s.Cos, r2 = r * r, a2 = a * a, sig = s.Sigma, del = s.Delta, f = s.F, sig2 = sig * sig, r4 = r2 * r2;
            FR = 2 * m * (sig - 2 * r2) / sig2; FC = -4 * m * a2 * r * c / sig2;
            AR = -2 * a2 * c * c / (r2 * r); AC = 2 * a2 * c / r2;
            double k = (2 * m * r - a2) / del, kR = (2 * m * del - (2 * m * r - a2) * (2 * r - 2 * m)) / (del * del);
            CR = AR * k + s.A * kR; CC = AC * k;
            DR = a2 * FR / r4 - 4 * a2 * (1 + f) / (r4 * r); DC = a2 * FC / r4;
            GR = -a * FR / r2 + 2 * a * f / (r2 * r); GC = -a * FC / r2;
        }
    }

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        var s = new Scalars(in x, Mass, Spin);
        Lower(in s, x[1], x[2], out g);
        Raise(in s, x[1], x[2], Spin, out inverse);
        var p = new Partials(in s, Mass, Spin);
        double r = s.R, c = s.Cos;
        Double3 n = s.N;
        double wx = -x[2], wy = x[1];
        dg = default;
        for (int kk = 1; kk <= 3; kk++)
        {
            double nk = n[kk - 1];
            // ∂_k r = n_k, ∂_k c = (δ_kz − c n_k)/r.
            double dc = ((kk == 3 ? 1 : 0) - c * nk) / r;
            double Fk = p.FR * nk + p.FC * dc, Gk = p.GR * nk + p.GC * dc, Ak = p.AR * nk + p.AC * dc, Ck = p.CR * nk + p.CC * dc, Dk = p.DR * nk + p.DC * dc;
            // ∂_k w = (0, 1, 0) for k = x, (−1, 0, 0) for k = y.
            double dwx = kk == 2 ? -1 : 0, dwy = kk == 1 ? 1 : 0;
            // ∂_k n_i = (δ_ik − n_i n_k)/r.
            double dnx = ((kk == 1 ? 1 : 0) - n.X * nk) / r, dny = ((kk == 2 ? 1 : 0) - n.Y * nk) / r, dnz = ((kk == 3 ? 1 : 0) - n.Z * nk) / r;
            int o = kk * 10;
            ref Packed40 d = ref dg.C;
            d[o + 0] = Fk;
            d[o + 1] = Gk * wx + s.G * dwx;
            d[o + 2] = Gk * wy + s.G * dwy;
            d[o + 3] = 0;
            d[o + 4] = Ak + Ck * n.X * n.X + 2 * s.C * dnx * n.X + Dk * wx * wx + 2 * s.D * dwx * wx;
            d[o + 5] = Ck * n.X * n.Y + s.C * (dnx * n.Y + n.X * dny) + Dk * wx * wy + s.D * (dwx * wy + wx * dwy);
            d[o + 6] = Ck * n.X * n.Z + s.C * (dnx * n.Z + n.X * dnz);
            d[o + 7] = Ak + Ck * n.Y * n.Y + 2 * s.C * dny * n.Y + Dk * wy * wy + 2 * s.D * dwy * wy;
            d[o + 8] = Ck * n.Y * n.Z + s.C * (dny * n.Z + n.Y * dnz);
            d[o + 9] = Ak + Ck * n.Z * n.Z + 2 * s.C * dnz * n.Z;
        }
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma)
    {
        MetricDerivatives(in x, out _, out Metric4 inverse, out MetricDerivative4 dg);
        GeodesicMath.Christoffel(in inverse, in dg, out gamma);
    }

    /// <summary>
    /// −Γ^μ_αβ k^α k^β from the structure of the remarks without forming ∂g: with ℓ = g·k, D = k^j∂_j (k held fixed),
    /// s_n = n·k, s_w = w·k, Γ_νkk = D ℓ_ν − ½ ∂_ν g(k, k), where Dw = (−k_y, k_x, 0), Dn = (k − n s_n)/r, D s_n = (|k|² − s_n²)/r,
    /// D s_w = 0, ∂_x s_w = k_y, ∂_y s_w = −k_x; raised with the closed-form g^μν.
    /// </summary>
    public Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k)
    {
        var s = new Scalars(in x, Mass, Spin);
        var p = new Partials(in s, Mass, Spin);
        double r = s.R, c = s.Cos, kt = k[0], kx = k[1], ky = k[2], kz = k[3];
        Double3 n = s.N;
        double wx = -x[2], wy = x[1];
        double sn = n.X * kx + n.Y * ky + n.Z * kz, sw = wx * kx + wy * ky, kk = kx * kx + ky * ky + kz * kz;
        // Scalar gradients ∇S = S_r n + S_c (ẑ − c n)/r: along k (D) and as vectors.
        // Static local functions (no captured closure, which GPU kernel compilers cannot lay out).
        static double GnR(double sr, double sc, double c, double r) => sr - sc * c / r; // coefficient of n in ∇S
        static double Zc(double sc, double r) => sc / r;                                // coefficient of ẑ in ∇S
        static double Dof(double sr, double sc, double c, double r, double sn, double kz) => GnR(sr, sc, c, r) * sn + Zc(sc, r) * kz;
        double dF = Dof(p.FR, p.FC, c, r, sn, kz), dG = Dof(p.GR, p.GC, c, r, sn, kz), dA = Dof(p.AR, p.AC, c, r, sn, kz),
            dC = Dof(p.CR, p.CC, c, r, sn, kz), dD = Dof(p.DR, p.DC, c, r, sn, kz);
        double dwx = -ky, dwy = kx;
        double dnx = (kx - n.X * sn) / r, dny = (ky - n.Y * sn) / r, dnz = (kz - n.Z * sn) / r, dsn = (kk - sn * sn) / r;
        // D ℓ_ν.
        double t1t = dF * kt + dG * sw;
        double t1x = dG * wx * kt + s.G * dwx * kt + dA * kx + dC * n.X * sn + s.C * (dnx * sn + n.X * dsn) + dD * wx * sw + s.D * dwx * sw;
        double t1y = dG * wy * kt + s.G * dwy * kt + dA * ky + dC * n.Y * sn + s.C * (dny * sn + n.Y * dsn) + dD * wy * sw + s.D * dwy * sw;
        double t1z = dA * kz + dC * n.Z * sn + s.C * (dnz * sn + n.Z * dsn);
        // ½ ∂_j g(k, k) with g(k, k) = −(1 − f)k_t² + 2G k_t s_w + A|k|² + C s_n² + D s_w².
        double q = 0.5 * kt * kt, h = kt * sw, e = 0.5 * kk, u = 0.5 * sn * sn, v = 0.5 * sw * sw;
        double an = GnR(p.FR, p.FC, c, r) * q + GnR(p.GR, p.GC, c, r) * h + GnR(p.AR, p.AC, c, r) * e + GnR(p.CR, p.CC, c, r) * u
            + GnR(p.DR, p.DC, c, r) * v;
        double az = Zc(p.FC, r) * q + Zc(p.GC, r) * h + Zc(p.AC, r) * e + Zc(p.CC, r) * u + Zc(p.DC, r) * v;
        double ws = s.G * kt + s.D * sw, cs = s.C * sn / r; // from ∂_j s_w and ∂_j s_n = (k_j − n_j s_n)/r
        double t2x = an * n.X + ws * ky + cs * (kx - n.X * sn);
        double t2y = an * n.Y - ws * kx + cs * (ky - n.Y * sn);
        double t2z = an * n.Z + az + cs * (kz - n.Z * sn);
        double lt = t1t, lx = t1x - t2x, ly = t1y - t2y, lz = t1z - t2z;
        // Raise: g^tt = P_tt, g^ti = h w^i, g^ij = p δ + q n n + w2 w w (the remarks), and negate.
        double r2 = r * r, a2 = Spin * Spin, sin2 = 1 - c * c, sd = s.Sigma * s.Delta;
        double ptt = -((r2 + a2) * (r2 + a2) - a2 * s.Delta * sin2) / sd, hh = -Spin * s.F / s.Delta;
        double pp = r2 / s.Sigma, qq = (s.Delta - r2) / s.Sigma, w2 = -a2 / sd;
        double lw = wx * lx + wy * ly, ln = n.X * lx + n.Y * ly + n.Z * lz;
        return new Vector4d(
            -(ptt * lt + hh * lw),
            -(hh * wx * lt + pp * lx + qq * n.X * ln + w2 * wx * lw),
            -(hh * wy * lt + pp * ly + qq * n.Y * ln + w2 * wy * lw),
            -(pp * lz + qq * n.Z * ln));
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, -x[2], x[1], 0);
    public double OrbitalRadius(in Vector4d x) => RadiusAt(in x);
    /// <summary>0: never treated as flat (vacuum shortcuts are for Gordon media).</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    public double KeplerianAngularVelocity(double r) => Math.Sqrt(Mass) / (r * Math.Sqrt(r) + Spin * Math.Sqrt(Mass));

    /// <summary>Not a spherical-type chart: the scene position is (X, Y, Z) itself.</summary>
    /// <remarks>All three bounds are NaN (the envelope never asks a Cartesian chart; were it to, the NaN bound would end the ray as a
    /// numerical failure). Not an exception, so GPU kernels, which cannot throw, compile the shared envelope code.</remarks>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        radius = slope = bend = double.NaN;
}
