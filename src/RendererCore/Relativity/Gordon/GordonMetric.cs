using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Gordon's (1923) optical metric of a moving dielectric on flat spacetime, Cartesian chart (t, x, y, z), c = 1:
/// ĝ_μν = η_μν + (1 − 1/n²) u_μ u_ν with index n(x) from <typeparamref name="TIndex"/> and 4-velocity
/// u = γ(1, v(x)) of the medium (v from <typeparamref name="TVelocity"/>); light follows null geodesics of ĝ. Closed-form inverse
/// ĝ^μν = η^μν − (n² − 1) u^μ u^ν (from u·u = −1), exact first partials from ∇n and ∂v (static: ∂_t ĝ = 0).
/// At rest ĝ = diag(−1/n², 1, 1, 1), conformal to −dt² + n²dx², whose null geodesics are Fermat's GRIN rays.
/// </summary>
/// <remarks>
/// One copy for every backend: the CPU instantiates it over the snapshot's <see cref="FieldSystem"/>,
/// <see cref="MediumVelocityField"/> and <see cref="FieldVolumes"/>; a GPU kernel over device-buffer tables of the same
/// data (<see cref="TableField{TTable}"/>, <see cref="FlatVelocityField{TRegions}"/>, <see cref="FlatFieldVolumes{TBoxes, TCells}"/>),
/// which answer bit for bit alike.
/// </remarks>
public readonly struct GordonMetric<TIndex, TVelocity, TVolumes> : IMetricField
    where TIndex : struct, IRefractiveIndexField
    where TVelocity : struct, IMediumVelocity
    where TVolumes : struct, IFieldVolumes
{
    private readonly TIndex _index;
    private readonly TVelocity _velocity;
    private readonly TVolumes _media;
    private readonly byte _hasMedia; // a byte, not a bool: kernel arguments take blittable types only

    public GordonMetric(TIndex index, TVelocity velocity) { _index = index; _velocity = velocity; }

    /// <param name="index">n(x).</param>
    /// <param name="velocity">v(x) of the medium.</param>
    /// <param name="media">
    /// The fields' support boxes, outside which n ≡ 1 exactly, so ĝ = η there whatever the velocity: rays cross the
    /// space between them in one straight segment (<see cref="FlatRunLength"/>). Without them nothing is assumed flat.
    /// </param>
    public GordonMetric(TIndex index, TVelocity velocity, TVolumes media)
    {
        _index = index; _velocity = velocity; _media = media; _hasMedia = 1;
    }

    public TIndex Index => _index;
    public TVelocity Velocity => _velocity;
    /// <summary>The media boxes (meaningful only when <see cref="HasMedia"/>).</summary>
    public TVolumes Media => _media;
    /// <summary>Whether the metric was given media boxes (so it flies straight between them).</summary>
    public bool HasMedia => _hasMedia != 0;

    public MetricChart Chart => MetricChart.Cartesian;
    public double HorizonRadius => 0;
    public bool IsInsideHorizon(in Vector4d x, double margin) => false;

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return new Double3(x[1], x[2], x[3]);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, -x[2], x[1], 0);
    public double OrbitalRadius(in Vector4d x) => Math.Sqrt(x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
    public double KeplerianAngularVelocity(double r) => 0;

    /// <summary>Not a spherical-type chart: the scene position is (x, y, z) itself.</summary>
    /// <remarks>All three bounds are NaN (the envelope never asks a Cartesian chart; were it to, the NaN bound would end the ray as a
    /// numerical failure). Not an exception, so GPU kernels, which cannot throw, compile the shared envelope code.</remarks>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        radius = slope = bend = double.NaN;

    /// <summary>
    /// Outside every medium box (n ≡ 1, so ĝ = η): the distance along the spatial direction of k to the nearest box
    /// ahead (+∞ if none); inside one, or without boxes, 0.
    /// </summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k)
    {
        if (_hasMedia == 0) return 0;
        var p = new Double3(x[1], x[2], x[3]);
        var d = new Double3(k[1], k[2], k[3]);
        double len = d.Length();
        if (!(len > 0) || _media.Contains(p)) return 0;
        return _media.EntryDistance(p, d / len);
    }

    /// <summary>The medium's covariant 4-velocity u_μ = γ(−1, v) at a scene point, with n there.</summary>
    public Vector4d CovariantVelocity(Double3 p, out double n)
    {
        n = _index.IndexAt(p, out _);
        Double3 v = _velocity.At(p, out _);
        double gamma = 1 / Math.Sqrt(1 - v.LengthSquared());
        return new Vector4d(-gamma, gamma * v.X, gamma * v.Y, gamma * v.Z);
    }

    public void Metric(in Vector4d x, out Metric4 g)
    {
        Vector4d u = CovariantVelocity(new Double3(x[1], x[2], x[3]), out double n);
        Build(1 - 1 / (n * n), in u, out g);
    }

    public void InverseMetric(in Vector4d x, out Metric4 inverse)
    {
        Vector4d u = CovariantVelocity(new Double3(x[1], x[2], x[3]), out double n);
        BuildInverse(n, in u, out inverse);
    }

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        var p = new Double3(x[1], x[2], x[3]);
        double n = _index.IndexAt(p, out Double3 dn);
        Double3 v = _velocity.At(p, out VelocityGradient jv);
        double gamma = 1 / Math.Sqrt(1 - v.LengthSquared());
        var u = new Vector4d(-gamma, gamma * v.X, gamma * v.Y, gamma * v.Z);
        double a = 1 - 1 / (n * n);
        Build(a, in u, out g);
        BuildInverse(n, in u, out inverse);

        dg = default;
        double g3 = gamma * gamma * gamma;
        for (int j = 0; j < 3; j++)
        {
            double da = 2 * dn[j] / (n * n * n);
            Double3 dv = jv.Column(j);
            double dGamma = g3 * Double3.Dot(v, dv);
            var du = new Vector4d(-dGamma, dGamma * v.X + gamma * dv.X, dGamma * v.Y + gamma * dv.Y, dGamma * v.Z + gamma * dv.Z);
            int alpha = j + 1;
            for (int mu = 0; mu < 4; mu++)
                for (int nu = mu; nu < 4; nu++)
                    dg[alpha, mu, nu] = da * u[mu] * u[nu] + a * (du[mu] * u[nu] + u[mu] * du[nu]);
        }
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

    private static void Build(double a, in Vector4d u, out Metric4 g)
    {
        g = Metric4.Minkowski();
        for (int mu = 0; mu < 4; mu++)
            for (int nu = mu; nu < 4; nu++)
                g[mu, nu] += a * u[mu] * u[nu];
    }

    /// <summary>η^μν − (n² − 1) u^μ u^ν; u^μ = η^μν u_ν flips the time component's sign.</summary>
    private static void BuildInverse(double n, in Vector4d uLower, out Metric4 inverse)
    {
        var up = new Vector4d(-uLower[0], uLower[1], uLower[2], uLower[3]);
        double b = n * n - 1;
        inverse = Metric4.Minkowski();
        for (int mu = 0; mu < 4; mu++)
            for (int nu = mu; nu < 4; nu++)
                inverse[mu, nu] -= b * up[mu] * up[nu];
    }
}
