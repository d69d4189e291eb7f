using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.Relativity;
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>
/// Far from the hole a medium must refract as in flat space: a Luneburg lens (radius 1, at the scene origin) traced as
/// a null geodesic of <see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/> over Schwarzschild against the Tier-0 GRIN
/// ray through the same field. The hole sits at scene (0, −D, 0), D = 100, in a chart rotated against the scene
/// (sceneFromChart = translation · rotation), so the placement path is exercised too.
/// </summary>
/// <remarks>
/// What gravity leaves. The rays pass the hole at b ≈ D; over the whole line they would be deflected by 4M/b, and
/// over the traced stretch x ∈ [−5, 5] by about (2M/b)·(10/D) = 0.2M/b. The Kerr–Schild chart also differs from the
/// static observer's local frame by O(2M/D) (f = 2M/r), which deforms the lens by that relative amount in its own
/// frame. So the residual is O(M/D), bounded by 4M/b: with M = 10⁻⁹ (the lens at r = 10¹¹ M) that is 4·10⁻¹¹,
/// below the two tiers' agreement (~3·10⁻¹⁰, the same over a Minkowski background). At M = 10⁻⁴ the residual is
/// visible, 0.17 × 4M/b, and scales with M (first order in M/D).
/// </remarks>
public class CurvedMediumFarFieldTests
{
    private const double D = 100, LensRadius = 1, Plane = 5;
    private static readonly Affine3 SceneFromChart = Affine3.Translation(new Double3(0, -D, 0)).Compose(Affine3.RotationZ(0.3));
    private readonly ITestOutputHelper _out;
    public CurvedMediumFarFieldTests(ITestOutputHelper output) { _out = output; }

    private static SceneSnapshot Lens() => TransportHarness.Snapshot(new FieldSourceDesc
    {
        Path = "fields/luneburg", Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Luneburg, ROuter = LensRadius,
    });

    /// <summary>Tier 0: DOPRI5 at 1e-12; the exit line carried to the plane x = 5.</summary>
    private static (Double3 Point, Double3 Direction) Grin(SceneSnapshot lens, Double3 origin)
    {
        var settings = TransportHarness.Settings(IntegratorKind.DOPRI5, 0.01, tolerance: 1e-12, maxStep: 0.05, escapeRadius: 2 * Plane);
        var (result, _) = TransportHarness.Trace(lens, settings, origin, Double3.UnitX);
        Assert.Equal(TerminationCode.Escaped, result.Termination);
        Double3 p = result.Final.Position, d = result.Final.Direction;
        return (p + d * ((Plane - p.X) / d.X), d);
    }

    /// <summary>Tier 2 over Schwarzschild of mass M (M = 0: Minkowski).</summary>
    private static (Double3 Point, Double3 Direction) Geodesic(SceneSnapshot lens, double mass, Double3 origin) => mass == 0
        ? Geodesic(CurvedGordonMedia.Exact(new MinkowskiMetric(), lens, MediumVelocityField.AtRest, SceneFromChart), origin)
        : Geodesic(CurvedGordonMedia.Exact(KerrSchildMetric.Schwarzschild(mass), lens, MediumVelocityField.AtRest, SceneFromChart), origin);

    /// <summary>Tier 2: DOPRI5 at 1e-12 in the chart, stopped on the scene plane x = 5 (dense output).</summary>
    private static (Double3 Point, Double3 Direction) Geodesic<TMetric>(TMetric metric, Double3 origin) where TMetric : struct, IMetricField
    {
        Affine3 chartFromScene = SceneFromChart.Inverse();
        Double3 q = chartFromScene.TransformPoint(origin), d = chartFromScene.TransformVector(Double3.UnitX);
        var x = new Vector4d(0, q.X, q.Y, q.Z);
        metric.Metric(in x, out Metric4 g);
        // Future-directed null k = (k^t, d): g_tt k_t² + 2 g_ti d^i k_t + g_ij d^i d^j = 0, the positive root.
        double b = 2 * (g[0, 1] * d.X + g[0, 2] * d.Y + g[0, 3] * d.Z), c = g.Norm(new Vector4d(0, d.X, d.Y, d.Z));
        double kt = (-b - Math.Sqrt(b * b - 4 * g[0, 0] * c)) / (2 * g[0, 0]);
        var start = new RayState4(in x, new Vector4d(kt, d.X, d.Y, d.Z));
        double SceneX(in RayState4 s) => SceneFromChart.TransformPoint(new Double3(s.X[1], s.X[2], s.X[3])).X;
        RayState4 end = GeodesicTestKit.Integrate(metric, start, 1e-12, s => SceneX(in s) >= Plane, out _, null, s => SceneX(in s) - Plane,
            maxStep: 0.05);
        Double3 k = SceneFromChart.TransformVector(new Double3(end.K[1], end.K[2], end.K[3]));
        return (SceneFromChart.TransformPoint(new Double3(end.X[1], end.X[2], end.X[3])), k.Normalized());
    }

    [Theory]
    [InlineData(0.3, 0.0)]
    [InlineData(0.6, 0.2)]
    [InlineData(-0.45, -0.5)]
    public void DistantLensRefractsAsInFlatSpace(double y0, double z0)
    {
        SceneSnapshot lens = Lens();
        var origin = new Double3(-Plane, y0, z0);
        var (p0, d0) = Grin(lens, origin);
        var (p2, d2) = Geodesic(lens, 1e-9, origin);
        var (pf, df) = Geodesic(lens, 0, origin);
        double dir = (d0 - d2).Length(), pos = (p0 - p2).Length();
        _out.WriteLine($"y0 = {y0}, z0 = {z0}: deflection {Math.Acos(d0.X):F4} rad; M = 1e-9: |Δdirection| {dir:E2}, |Δposition| {pos:E2}; " +
                       $"vs the same geodesic over Minkowski: {(df - d2).Length():E2}, {(pf - p2).Length():E2}; Minkowski vs Tier 0: {(df - d0).Length():E2}");
        Assert.True(Math.Acos(d0.X) > 0.2, "the lens must bend the ray strongly");
        // Tier 0 vs Tier 2, both DOPRI5 at 1e-12: measured ≤ 3.5e-10 in direction and ≤ 2.6e-9 on the plane, the same as
        // the geodesic over Minkowski shows against Tier 0 (3.0e-10): integration through the lens rim, where ∇n jumps
        // (and the Luneburg focus lies on the rim), not gravity. Bounds about 8× those.
        Assert.True(dir < 3e-9, $"directions {d0} vs {d2}");
        Assert.True(pos < 2e-8, $"plane points {p0} vs {p2}");
        // The same geodesic integrator over Schwarzschild and over Minkowski: what is left is gravity, ≤ 4M/b = 4e-11,
        // plus the noise of different step sequences; measured 4.9–6.2e-11 rad. Bound 5e-10.
        Assert.True((df - d2).Length() < 5e-10, $"Schwarzschild {d2} vs Minkowski {df}");
    }

    [Fact]
    public void ResidualIsFirstOrderInTheMass()
    {
        SceneSnapshot lens = Lens();
        var origin = new Double3(-Plane, 0.6, 0.2);
        var (_, d0) = Grin(lens, origin);
        double Residual(double mass) => (Geodesic(lens, mass, origin).Direction - d0).Length();
        double big = Residual(1e-4), small = Residual(1e-5);
        _out.WriteLine($"|Δdirection|: M = 1e-4: {big:E3} ({big / (4e-4 / D):F3} × 4M/b), M = 1e-5: {small:E3}; ratio {big / small:F4}");
        // Within the 4M/b scale (measured 0.173 × 4M/b, in line with the ~0.1–0.2 the stretch x ∈ [−5, 5] and the
        // lens deformation suggest), and linear in M: a tenfold mass gives ten times the residual up to the relative
        // O(M/D) = 1e-6 second-order term and the ~1e-10 integration noise on the smaller residual (6.9e-8), 0.2 % in
        // all; measured ratio 10.003, bound 1 %.
        Assert.True(big < 4e-4 / D && big > 0.05 * 4e-4 / D, $"residual {big} against 4M/b = {4e-4 / D}");
        Assert.InRange(big / small, 9.9, 10.1);
    }
}
