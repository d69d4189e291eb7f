using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// Kerr in Boyer–Lindquist coordinates (t, r, θ, φ), for comparison with the Kerr–Schild chart:
/// ds² = −(1 − 2Mr/Σ)dt² − (4Mar sin²θ/Σ)dt dφ + (Σ/Δ)dr² + Σdθ² + (r² + a² + 2Ma²r sin²θ/Σ)sin²θ dφ²,
/// Σ = r² + a²cos²θ, Δ = r² − 2Mr + a². Singular at the horizon (Δ = 0) and on the axis (sinθ = 0).
/// Scene position = r(sinθ cosφ, sinθ sinφ, cosθ) (spherical, not the oblate Kerr–Schild map, which also twists
/// the azimuth by ∫a/Δ dr + arg(r + ia): the two O(a/r) twists cancel, so far away the same event's scene azimuth
/// differs by −aM/r² and its polar angle by (a²/2r²) sinθ cosθ; ChartComparisonTests). ∂g is closed form.
/// </summary>
public readonly struct BoyerLindquistKerrMetric : IMetricField
{
    public readonly double Mass, Spin;
    private readonly double _horizon, _photonOrbit;

    public BoyerLindquistKerrMetric(double mass, double spin)
    {
        if (!(mass > 0)) throw new ArgumentOutOfRangeException(nameof(mass), "mass must be > 0");
        if (!(Math.Abs(spin) <= mass)) throw new ArgumentOutOfRangeException(nameof(spin), "need |a| ≤ M");
        Mass = mass; Spin = spin;
        _horizon = mass + Math.Sqrt(Math.Max(0, mass * mass - spin * spin));
        _photonOrbit = HorizonStop.KerrProgradePhotonOrbit(mass, spin);
    }

    public MetricChart Chart => MetricChart.Spherical;
    public double HorizonRadius => _horizon;
    /// <summary>r at or inside <see cref="HorizonStop.Radius"/>.</summary>
    public bool IsInsideHorizon(in Vector4d x, double margin) => x[1] <= HorizonStop.Radius(_horizon, _photonOrbit, margin);

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return SphericalEmbedding.ToCartesian(x[1], x[2], x[3]);
    }

    public void Metric(in Vector4d x, out Metric4 g) => MetricDerivatives(in x, out g, out _, out _);
    public void InverseMetric(in Vector4d x, out Metric4 inverse) => MetricDerivatives(in x, out _, out inverse, out _);

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        double r = x[1], M = Mass, a = Spin, a2 = a * a;
        ScalarMath.SinCos(x[2], out double st, out double ct);
        double S = st * st, St = 2 * st * ct;           // sin²θ and its θ-derivative
        double sig = r * r + a2 * ct * ct, sigR = 2 * r, sigT = -a2 * St;
        double del = r * r - 2 * M * r + a2, delR = 2 * r - 2 * M;
        double sig2 = sig * sig, q = (sig - 2 * r * r) / sig2; // ∂_r (r/Σ)

        double gtt = -1 + 2 * M * r / sig, gtp = -2 * M * a * r * S / sig;
        double grr = sig / del, gthth = sig, gpp = (r * r + a2) * S + 2 * M * a2 * r * S * S / sig;
        g = Metric4.Diagonal(gtt, grr, gthth, gpp);
        g[0, 3] = gtp;

        // (t, φ) block inverse; its determinant is −Δ sin²θ.
        double det = gtt * gpp - gtp * gtp;
        inverse = Metric4.Diagonal(gpp / det, del / sig, 1 / sig, gtt / det);
        inverse[0, 3] = -gtp / det;

        dg = default;
        dg[1, 0, 0] = 2 * M * q;
        dg[2, 0, 0] = -2 * M * r * sigT / sig2;
        dg[1, 0, 3] = -2 * M * a * S * q;
        dg[2, 0, 3] = -2 * M * a * r * (St * sig - S * sigT) / sig2;
        dg[1, 1, 1] = (sigR * del - sig * delR) / (del * del);
        dg[2, 1, 1] = sigT / del;
        dg[1, 2, 2] = sigR;
        dg[2, 2, 2] = sigT;
        dg[1, 3, 3] = 2 * r * S + 2 * M * a2 * S * S * q;
        dg[2, 3, 3] = (r * r + a2) * St + 2 * M * a2 * r * (2 * S * St * sig - S * S * sigT) / sig2;
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma)
    {
        MetricDerivatives(in x, out _, out Metric4 inverse, out MetricDerivative4 dg);
        GeodesicMath.Christoffel(in inverse, in dg, out gamma);
    }

    public Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k)
    {
        MetricDerivatives(in x, out _, out Metric4 inverse, out MetricDerivative4 dg);
        return GeodesicMath.Acceleration(in inverse, in dg, in k);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, 0, 0, 1);
    public double OrbitalRadius(in Vector4d x) => x[1];
    /// <summary>0: never treated as flat (vacuum shortcuts are for Gordon media).</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    public double KeplerianAngularVelocity(double r) => Math.Sqrt(Mass) / (r * Math.Sqrt(r) + Spin * Math.Sqrt(Mass));

    /// <summary>R = r: sup R = max(|lo|, |hi|), R′ = 1, R″ = 0.</summary>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        SphericalEmbedding.RadiusBounds(lo, hi, out radius, out slope, out bend);
}
