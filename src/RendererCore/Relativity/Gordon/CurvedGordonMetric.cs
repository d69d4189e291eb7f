using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// Gordon's optical metric of a dielectric on a curved background g (Cartesian chart, c = G = 1):
/// ĝ_μν = g_μν + (1 − 1/n²) u_μ u_ν, u_μ = g_μν u^ν, whose null geodesics are the light rays in the medium.
/// u is the medium's 4-velocity, u = U/√N with U = ξ_t + v^i ∂_i = (1, v) (v = dx^i/dt, the coordinate velocity;
/// v = 0: the static observer) and N = −g(U, U) &gt; 0. With W_μ = g_μν U^ν this is ĝ = g + (1 − 1/n²)/N · W W,
/// and the inverse is closed form, ĝ^μν = g^μν − (n² − 1)/N · U^μ U^ν (g(u, u) = −1). n is evaluated at the scene
/// point sceneFromChart·(x¹, x², x³); v comes from <typeparamref name="TMedium"/> in scene axes and is rotated
/// into the chart. One copy for every backend: the CPU instantiates it over <see cref="CurvedMedium"/> and the
/// snapshot's <see cref="FieldSystem"/>, a GPU kernel over <see cref="FlatCurvedMedium{TBoxes, TRegions}"/> and a field
/// table in device buffers. Exact first partials from ∂g, ∇n and ∂v (see <see cref="MetricDerivatives"/>).
/// </summary>
/// <remarks>
/// Outside the media boxes (<see cref="CurvedMediaSupport"/>), and wherever n = 1 with ∇n = 0, ĝ = g and every
/// call goes straight to the background's own code (its specialised geodesic acceleration included) after a box
/// test. Horizon, scene embedding, orbital radius, Keplerian Ω and the axial Killing vector are the background's;
/// so is <see cref="ToScene"/>, in the metric's own frame, which <see cref="GeodesicTransport{TMetric, TIntegrator}"/>
/// maps into the scene with its <see cref="MetricPlacement"/>: <c>sceneFromChart</c> must be that placement's
/// <see cref="MetricPlacement.SceneFromMetric"/>, so n is read where the ray really is. Only Cartesian charts are accepted (Minkowski,
/// Kerr–Schild Kerr and Schwarzschild, Expression): the index and velocity live in Euclidean scene coordinates.
/// The metric assumes N &gt; 0 wherever n ≠ 1; <see cref="CurvedGordonValidation"/> checks that at set-up.
/// </remarks>
public readonly struct CurvedGordonMetric<TBackground, TIndex, TMedium> : IMetricField
    where TBackground : struct, IMetricField
    where TIndex : struct, IRefractiveIndexField
    where TMedium : struct, ICurvedMedium
{
    private readonly TBackground _background;
    private readonly TIndex _index;
    private readonly TMedium _medium;
    // Whether the background is Minkowski (exactly flat between media), decided once here: kernels cannot compare types.
    private readonly byte _flatBackground;

    /// <param name="background">The spacetime g (Cartesian chart).</param>
    /// <param name="index">n and ∇n in scene coordinates.</param>
    /// <param name="medium">
    /// The medium's v(x) (|v| &lt; 1) and support boxes in scene coordinates, and the rigid map from chart (x¹, x², x³) to scene
    /// coordinates: the metric's placement (<see cref="MetricPlacement.SceneFromMetric"/>).
    /// </param>
    /// <exception cref="Snapshot.SnapshotBuildException">The background's chart is not Cartesian (the message names the fix).</exception>
    public CurvedGordonMetric(TBackground background, TIndex index, TMedium medium)
    {
        CurvedGordonValidation.RequireCartesianChart(in background);
        _background = background; _index = index; _medium = medium;
        _flatBackground = typeof(TBackground) == typeof(MinkowskiMetric) ? (byte)1 : (byte)0;
    }

    public TBackground Background => _background;
    public TIndex Index => _index;
    public TMedium Medium => _medium;

    public MetricChart Chart => _background.Chart;
    public double HorizonRadius => _background.HorizonRadius;

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public bool IsInsideHorizon(in Vector4d x, double margin) => _background.IsInsideHorizon(in x, margin);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Double3 ToScene(in Vector4d x, out int side) => _background.ToScene(in x, out side);

    public Vector4d AxialKillingVector(in Vector4d x) => _background.AxialKillingVector(in x);
    public double OrbitalRadius(in Vector4d x) => _background.OrbitalRadius(in x);
    public double KeplerianAngularVelocity(double r) => _background.KeplerianAngularVelocity(r);

    /// <summary>The background's (media need a Cartesian chart, which has no radial scene map).</summary>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        _background.SceneRadiusBounds(lo, hi, out radius, out slope, out bend);

    /// <summary>The scene point of chart point x: sceneFromChart·(x¹, x², x³).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Double3 ScenePoint(in Vector4d x) => _medium.PointToScene(new Double3(x[1], x[2], x[3]));

    /// <summary>
    /// Only over an exactly flat background (Minkowski) and between media: the distance to the next medium box along
    /// k's spatial direction, as <see cref="GordonMetric{TIndex, TVelocity, TVolumes}.FlatRunLength"/>; 0 otherwise.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public double FlatRunLength(in Vector4d at, in Vector4d along)
    {
        Vector4d x = at, k = along; // see Metric
        if (_flatBackground == 0) return 0;
        Double3 p = ScenePoint(in x);
        Double3 d = _medium.VectorToScene(new Double3(k[1], k[2], k[3]));
        double len = d.Length();
        if (!(len > 0) || _medium.Contains(p)) return 0;
        return _medium.EntryDistance(p, d / len);
    }

    /// <summary>
    /// The medium's 4-velocity u^μ at x and n there (u = U/√N; NaN where U is not timelike, and (1, 0, 0, 0)/√N
    /// with n = 1 outside the media).
    /// </summary>
    public Vector4d FourVelocity(in Vector4d x, out double n)
    {
        Double3 v = default;
        n = 1;
        if (InMediaBox(in x, out Double3 p) && MediumAt(p, out double nAt, out _, out Double3 vAt, out _)) { n = nAt; v = vAt; }
        var U = new Vector4d(1, v.X, v.Y, v.Z);
        _background.Metric(in x, out Metric4 g);
        return U * (1 / Math.Sqrt(-g.Norm(in U)));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public void Metric(in Vector4d at, out Metric4 g)
    {
        Vector4d x = at; // a local: ILGPU's compiler fails on a caller's field address passed on through this metric
        _background.Metric(in x, out g);
        if (InMediaBox(in x, out Double3 p)) AddMediumMetric(p, ref g);
    }

    private void AddMediumMetric(Double3 p, ref Metric4 g)
    {
        if (!MediumAt(p, out double n, out _, out Double3 v, out _)) return;
        var U = new Vector4d(1, v.X, v.Y, v.Z);
        Vector4d W = g.Apply(in U);
        double c = (1 - 1 / (n * n)) / -Vector4d.Contract(in U, in W);
        AddOuter(ref g, c, in W);
    }

    public void InverseMetric(in Vector4d at, out Metric4 inverse)
    {
        Vector4d x = at; // see Metric
        _background.InverseMetric(in x, out inverse);
        if (!InMediaBox(in x, out Double3 p) || !MediumAt(p, out double n, out _, out Double3 v, out _)) return;
        var U = new Vector4d(1, v.X, v.Y, v.Z);
        _background.Metric(in x, out Metric4 g);
        AddOuter(ref inverse, -(n * n - 1) / -g.Norm(in U), in U);
    }

    /// <summary>
    /// ĝ, ĝ⁻¹ and ∂ĝ. With c = (1 − 1/n²)/N: ∂_α ĝ_μν = ∂_α g_μν + ∂_α c W_μ W_ν + c(∂_α W_μ W_ν + W_μ ∂_α W_ν),
    /// ∂_α W_μ = ∂_α g_μν U^ν + g_μi ∂_α v^i, ∂_α N = −(∂_α g(U, U) + 2 W_i ∂_α v^i),
    /// ∂_α c = (2 ∂_α n/n³ − c ∂_α N)/N; n and v do not depend on t, ∂_t g comes from the background.
    /// </summary>
    public void MetricDerivatives(in Vector4d at, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        Vector4d x = at; // see Metric
        _background.MetricDerivatives(in x, out g, out inverse, out dg);
        if (InMediaBox(in x, out Double3 p) && MediumAt(p, out double n, out Double3 dn, out Double3 v, out VelocityGradient jv))
            AddMedium(n, dn, v, in jv, ref g, ref inverse, ref dg);
    }

    public void Christoffel(in Vector4d at, out Christoffel4 gamma)
    {
        Vector4d x = at; // see Metric
        if (!InMediaBox(in x, out Double3 p) || !MediumAt(p, out double n, out Double3 dn, out Double3 v, out VelocityGradient jv))
        {
            _background.Christoffel(in x, out gamma);
            return;
        }
        _background.MetricDerivatives(in x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg);
        AddMedium(n, dn, v, in jv, ref g, ref inverse, ref dg);
        GeodesicMath.Christoffel(in inverse, in dg, out gamma);
    }

    /// <summary>Outside the media boxes the background's own (often specialised) acceleration, after a box test.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public Vector4d GeodesicAcceleration(in Vector4d at, in Vector4d along)
    {
        Vector4d x = at, k = along; // see Metric
        return InMediaBox(in x, out Double3 p) ? MediumAcceleration(in x, in k, p) : _background.GeodesicAcceleration(in x, in k);
    }

    private Vector4d MediumAcceleration(in Vector4d x, in Vector4d k, Double3 p)
    {
        if (!MediumAt(p, out double n, out Double3 dn, out Double3 v, out VelocityGradient jv))
            return _background.GeodesicAcceleration(in x, in k);
        _background.MetricDerivatives(in x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg);
        AddMedium(n, dn, v, in jv, ref g, ref inverse, ref dg);
        return GeodesicMath.Acceleration(in inverse, in dg, in k);
    }

    /// <summary>The scene point of chart point x, and whether it lies in a medium box (outside them ĝ = g).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private bool InMediaBox(in Vector4d x, out Double3 p)
    {
        p = _medium.PointToScene(new Double3(x[1], x[2], x[3]));
        return _medium.Contains(p);
    }

    /// <summary>
    /// n, ∇n, v and ∂v/∂x^j at scene point p, all in chart axes; false (outputs unset) where n = 1 with ∇n = 0 (ĝ = g).
    /// </summary>
    private bool MediumAt(Double3 p, out double n, out Double3 dn, out Double3 v, out VelocityGradient jv)
    {
        n = _index.IndexAt(p, out dn);
        if (n == 1 && dn == default) { v = default; jv = default; return false; }
        v = _medium.At(p, out jv);
        if (_medium.IsPlaced)
        {
            // Scene = R·chart + T with R orthogonal: ∇n_c = Rᵀ∇n, v_c = Rᵀv, and column j of ∂v_c/∂x_c is Rᵀ(∂v/∂x)(R e_j).
            dn = _medium.VectorToMetric(dn);
            v = _medium.VectorToMetric(v);
            Double3 r0 = _medium.VectorToScene(Double3.UnitX), r1 = _medium.VectorToScene(Double3.UnitY), r2 = _medium.VectorToScene(Double3.UnitZ);
            jv = new VelocityGradient(
                _medium.VectorToMetric(jv.Dx * r0.X + jv.Dy * r0.Y + jv.Dz * r0.Z),
                _medium.VectorToMetric(jv.Dx * r1.X + jv.Dy * r1.Y + jv.Dz * r1.Z),
                _medium.VectorToMetric(jv.Dx * r2.X + jv.Dy * r2.Y + jv.Dz * r2.Z));
        }
        return true;
    }

    /// <summary>Turns the background's g, g⁻¹, ∂g into ĝ, ĝ⁻¹, ∂ĝ (formulas on <see cref="MetricDerivatives"/>).</summary>
    private static void AddMedium(double n, Double3 dn, Double3 v, in VelocityGradient jv, ref Metric4 g, ref Metric4 inverse,
        ref MetricDerivative4 dg)
    {
        var U = new Vector4d(1, v.X, v.Y, v.Z);
        Vector4d W = g.Apply(in U);
        double N = -Vector4d.Contract(in U, in W);
        double invN = 1 / N, n2 = n * n;
        double c = (1 - 1 / n2) * invN;
        for (int alpha = 0; alpha < 4; alpha++)
        {
            Double3 dv = alpha == 0 ? default : jv.Column(alpha - 1);
            double dA = alpha == 0 ? 0 : 2 * dn[alpha - 1] / (n2 * n);
            // ∂_α W from the background's ∂_α g before it is overwritten below.
            Vector4d dW = default;
            for (int mu = 0; mu < 4; mu++)
                dW[mu] = dg[alpha, mu, 0] + dg[alpha, mu, 1] * U[1] + dg[alpha, mu, 2] * U[2] + dg[alpha, mu, 3] * U[3]
                    + g[mu, 1] * dv.X + g[mu, 2] * dv.Y + g[mu, 3] * dv.Z;
            double dN = -(dg.Norm(alpha, in U) + 2 * (W[1] * dv.X + W[2] * dv.Y + W[3] * dv.Z));
            double dc = (dA - c * dN) * invN;
            for (int mu = 0; mu < 4; mu++)
                for (int nu = mu; nu < 4; nu++)
                    dg[alpha, mu, nu] += dc * W[mu] * W[nu] + c * (dW[mu] * W[nu] + W[mu] * dW[nu]);
        }
        AddOuter(ref g, c, in W);
        AddOuter(ref inverse, -(n2 - 1) * invN, in U);
    }

    /// <summary>t += s·w⊗w.</summary>
    private static void AddOuter(ref Metric4 t, double s, in Vector4d w)
    {
        for (int mu = 0; mu < 4; mu++)
            for (int nu = mu; nu < 4; nu++)
                t[mu, nu] += s * w[mu] * w[nu];
    }
}

/// <summary>Builds the CPU's <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/> (over <see cref="CurvedMedium"/>).</summary>
public static class CurvedGordonMetric
{
    /// <param name="background">The spacetime g (Cartesian chart).</param>
    /// <param name="index">n and ∇n in scene coordinates.</param>
    /// <param name="velocity">The medium's v(x) in scene coordinates (|v| &lt; 1).</param>
    /// <param name="media">Scene boxes outside which n ≡ 1.</param>
    /// <param name="sceneFromChart">
    /// Rigid map from chart (x¹, x², x³) to scene coordinates: the metric's placement
    /// (<see cref="MetricPlacement.SceneFromMetric"/>), identity for a metric at the origin with its axis on +z.
    /// </param>
    /// <exception cref="Snapshot.SnapshotBuildException">The background's chart is not Cartesian (the message names the fix).</exception>
    /// <exception cref="ArgumentException"><paramref name="sceneFromChart"/> is not a rotation plus translation (<see cref="MetricPlacement"/>).</exception>
    public static CurvedGordonMetric<TBackground, TIndex, CurvedMedium> Create<TBackground, TIndex>(TBackground background, TIndex index,
        MediumVelocityField velocity, CurvedMediaSupport media, Affine3 sceneFromChart)
        where TBackground : struct, IMetricField where TIndex : struct, IRefractiveIndexField
    {
        CurvedGordonValidation.RequireCartesianChart(in background); // before the placement's rigidity check, as the refusals expect
        return new(background, index, new CurvedMedium(velocity, media, sceneFromChart));
    }
}
