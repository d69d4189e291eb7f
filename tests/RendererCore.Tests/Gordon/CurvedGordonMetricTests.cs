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
using XPrimeRay.RendererCore.Tests.TestSupport;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>ĝ = g + (1 − 1/n²) u u on curved backgrounds: algebra, exact derivatives, and the vacuum shortcut.</summary>
public class CurvedGordonMetricTests
{
    private readonly ITestOutputHelper _out;
    public CurvedGordonMetricTests(ITestOutputHelper output) { _out = output; }

    // Chart → scene: a rotation about two axes plus a shift, so the chart/scene axis conversions are exercised.
    private static readonly Affine3 Placement = Affine3.Translation(new Double3(0.5, -1, 0.2)).Compose(Affine3.RotationZ(0.4).Compose(Affine3.RotationX(0.3)));
    private static readonly Double3 ChartCentre = new(6, 2, 1);
    private static readonly Double3 SceneCentre = Placement.TransformPoint(ChartCentre);

    // Speeds ≤ 0.3 near r ≈ 6.4 M, where f ≤ 2M/r ≈ 0.31 < (1 − 0.3)/1.3: U stays timelike at every test point.
    private static readonly VelocityProfile[] Profiles =
    [
        VelocityProfile.Uniform(new Double3(0.15, -0.2, 0.1)),
        VelocityProfile.RigidRotation(new Double3(0.02, 0.03, -0.025), SceneCentre),
        VelocityProfile.Vortex(1.0, 0.7, new Double3(0.3, 0.2, 1), SceneCentre + new Double3(0.2, 0.1, 0)),
        VelocityProfile.Expression(["0.1*sin(y)", "0.005*x*z", "0.1*cos(x + y)"]),
    ];

    // Chart points around the medium, outside Kerr's ergoregion (r ≈ 5–7 M).
    private static readonly Vector4d[] Points = [new(0, 6.5, 2.7, 0.7), new(3, 5.2, 1.1, 1.9), new(-1, 6.05, 1.4, 0.4)];

    private static readonly KerrSchildMetric Kerr = new(1, 0.9);

    private static CurvedGordonMetric<TBackground, BumpIndex, CurvedMedium> Medium<TBackground>(TBackground background, VelocityProfile profile,
        Affine3 sceneFromChart, Double3 centre) where TBackground : struct, IMetricField =>
        CurvedGordonMetric.Create(background, new BumpIndex(0.6, centre, 1.5), new MediumVelocityField([VelocityRegion.Everywhere(profile)]),
            CurvedMediaSupport.Everywhere(), sceneFromChart);

    /// <summary>A time-dependent, non-diagonal Expression background, so ∂_t ĝ comes from ∂_t g.</summary>
    private static ExpressionMetric Evolving() => new([
        "-(1 - 2/sqrt(x^2 + y^2 + z^2))*(1 + 0.05*t)", "0.05*sin(y)", "0", "0.02*x/10",
        "1 + 2/sqrt(x^2 + y^2 + z^2)", "0", "0", "1 + 2/sqrt(x^2 + y^2 + z^2)", "0.01*z", "1 + 2/sqrt(x^2 + y^2 + z^2)"]);

    [Fact]
    public void AnalyticDerivativesChristoffelsAndAccelerationMatchFiniteDifferences()
    {
        foreach (VelocityProfile profile in Profiles)
        {
            CheckDerivatives(Medium(Kerr, profile, Placement, SceneCentre), profile.Kind.ToString() + " on Kerr");
            CheckDerivatives(Medium(Evolving(), profile, Affine3.Identity, ChartCentre), profile.Kind.ToString() + " on Expression");
        }
    }

    private void CheckDerivatives<TMetric>(TMetric m, string label) where TMetric : struct, IMetricField
    {
        const double h = 1e-5;
        double worstDg = 0, worstGamma = 0, worstAcc = 0;
        var k = new Vector4d(1.1, 0.6, -0.5, 0.4);
        foreach (Vector4d x in Points)
        {
            m.MetricDerivatives(in x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg);
            var fdDg = default(MetricDerivative4);
            for (int a = 0; a < 4; a++)
            {
                Vector4d plus = x, minus = x;
                plus[a] += h; minus[a] -= h;
                m.Metric(in plus, out Metric4 gp);
                m.Metric(in minus, out Metric4 gm);
                for (int p = 0; p < 10; p++)
                {
                    fdDg[a, p] = (gp.C[p] - gm.C[p]) / (2 * h);
                    worstDg = Math.Max(worstDg, Math.Abs(fdDg[a, p] - dg[a, p]));
                    // Central-difference truncation h²/6·|∂³ĝ| ≲ 1e-10·O(10) plus rounding ε|ĝ|/h ≈ 1e-11: 1e-8 holds with margin.
                    Assert.True(Math.Abs(fdDg[a, p] - dg[a, p]) < 1e-8, $"{label} ∂_{a} slot {p}: analytic {dg[a, p]} vs FD {fdDg[a, p]}");
                }
            }
            // Γ from the finite-difference ∂ĝ and the cofactor inverse of ĝ: independent of the closed forms.
            GeodesicMath.Christoffel(g.Inverse(), in fdDg, out Christoffel4 reference);
            m.Christoffel(in x, out Christoffel4 gamma);
            // Γ ~ ĝ⁻¹∂ĝ: the 1e-8 derivative bound times inverse entries ≲ 5 gives 5e-8 (measured ≤ 5e-11); so does −Γkk for |k| ≈ 1.
            for (int c = 0; c < 40; c++) worstGamma = Math.Max(worstGamma, Math.Abs(gamma.C[c] - reference.C[c]));
            for (int c = 0; c < 40; c++) Assert.True(Math.Abs(gamma.C[c] - reference.C[c]) < 5e-8, $"{label} Γ slot {c}: {gamma.C[c]} vs {reference.C[c]}");
            Vector4d acc = m.GeodesicAcceleration(in x, in k), expected = reference.Acceleration(in k);
            for (int mu = 0; mu < 4; mu++) worstAcc = Math.Max(worstAcc, Math.Abs(acc[mu] - expected[mu]));
            for (int mu = 0; mu < 4; mu++) Assert.True(Math.Abs(acc[mu] - expected[mu]) < 5e-8, $"{label} acceleration {mu}: {acc[mu]} vs {expected[mu]}");
            // Closed-form inverse against the cofactor inverse (entries O(n²γ²) ≈ 5; rounding of the 4×4 sums).
            Metric4 cofactor = g.Inverse();
            for (int p = 0; p < 10; p++) Assert.True(Math.Abs(inverse.C[p] - cofactor.C[p]) < 1e-12, $"{label} inverse slot {p}");
        }
        _out.WriteLine($"{label}: max |∂ĝ − FD| {worstDg:E2}, |Γ − Γ_FD| {worstGamma:E2}, |a − a_FD| {worstAcc:E2}");
    }

    [Fact]
    public void MediumFourVelocityIsUnitTimelikeAndSeesItsOwnLightConeAtSpeedOneOverN()
    {
        foreach (VelocityProfile profile in Profiles)
        {
            var m = Medium(Kerr, profile, Placement, SceneCentre);
            foreach (Vector4d x in Points)
            {
                Vector4d u = m.FourVelocity(in x, out double n);
                Kerr.Metric(in x, out Metric4 g);
                m.Metric(in x, out Metric4 gHat);
                Assert.True(n > 1.01, "the point must be inside the medium");
                // g(u, u) = −1 by construction, ĝ(u, u) = −1 + (1 − 1/n²) = −1/n²: rounding of O(1) sums.
                Assert.Equal(-1, g.Norm(in u), 1e-13);
                Assert.Equal(-1 / (n * n), gHat.Norm(in u), 1e-13);
            }
        }
    }

    [Fact]
    public void FlatBackgroundReproducesTheFlatGordonMetric()
    {
        // GordonMetric builds u = γ(1, v) directly on η; the curved form normalises U = (1, v) with g = η instead.
        foreach (VelocityProfile profile in Profiles)
        {
            var index = new BumpIndex(0.6, ChartCentre, 1.5);
            var velocity = new MediumVelocityField([VelocityRegion.Everywhere(profile)]);
            var flat = new GordonMetric<BumpIndex, MediumVelocityField, FieldVolumes>(index, velocity);
            var curved = CurvedGordonMetric.Create<MinkowskiMetric, BumpIndex>(default, index, velocity, CurvedMediaSupport.Everywhere(), Affine3.Identity);
            foreach (Vector4d x in Points)
            {
                flat.MetricDerivatives(in x, out Metric4 g0, out Metric4 i0, out MetricDerivative4 d0);
                curved.MetricDerivatives(in x, out Metric4 g1, out Metric4 i1, out MetricDerivative4 d1);
                // Two algebraically different evaluations of the same tensors: a few ulps of O(1–10) entries.
                for (int p = 0; p < 10; p++)
                {
                    Assert.Equal(g0.C[p], g1.C[p], 1e-14);
                    Assert.Equal(i0.C[p], i1.C[p], 1e-13);
                }
                for (int c = 0; c < 40; c++) Assert.Equal(d0.C[c], d1.C[c], 1e-13);
            }
        }
    }

    [Fact]
    public void OutsideTheMediaEveryCallIsTheBackgroundsOwn()
    {
        var media = new CurvedMediaSupport([new Aabb3(new Double3(4, 0, -1), new Double3(8, 4, 3))], ["fields/lens"]);
        var m = CurvedGordonMetric.Create<KerrSchildMetric, BumpIndex>(Kerr, new BumpIndex(0.6, ChartCentre, 1.5),
            new MediumVelocityField([VelocityRegion.Everywhere(Profiles[0])]), media, Affine3.Identity);
        var outside = new Vector4d(2, -3, 5, 1);
        var k = new Vector4d(1, 0.3, -0.7, 0.2);
        m.MetricDerivatives(in outside, out Metric4 g, out Metric4 inv, out MetricDerivative4 dg);
        Kerr.MetricDerivatives(in outside, out Metric4 g0, out Metric4 inv0, out MetricDerivative4 dg0);
        // Bitwise: the shortcut must not even round differently from the background.
        for (int p = 0; p < 10; p++) { Assert.Equal(g0.C[p], g.C[p]); Assert.Equal(inv0.C[p], inv.C[p]); }
        for (int c = 0; c < 40; c++) Assert.Equal(dg0.C[c], dg.C[c]);
        Vector4d a0 = Kerr.GeodesicAcceleration(in outside, in k), a1 = m.GeodesicAcceleration(in outside, in k);
        for (int mu = 0; mu < 4; mu++) Assert.Equal(a0[mu], a1[mu]);
        // Inside the box the medium is there (n ≈ 1.6 at its centre): the ray bends differently.
        var inside = new Vector4d(0, 6, 2, 1);
        Vector4d b0 = Kerr.GeodesicAcceleration(in inside, in k), b1 = m.GeodesicAcceleration(in inside, in k);
        Assert.True((new Double3(b0[1], b0[2], b0[3]) - new Double3(b1[1], b1[2], b1[3])).Length() > 1e-2);
        Assert.Equal(Kerr.HorizonRadius, m.HorizonRadius);
        Assert.Equal(Kerr.OrbitalRadius(in inside), m.OrbitalRadius(in inside));
        Assert.Equal(Kerr.KeplerianAngularVelocity(7), m.KeplerianAngularVelocity(7));
        Assert.Equal(0, m.FlatRunLength(in outside, in k));
    }

    [Fact]
    public void FlatRunsOnlyOverMinkowskiAndBetweenMedia()
    {
        var media = new CurvedMediaSupport([new Aabb3(new Double3(4, -1, -1), new Double3(6, 1, 1))], ["fields/lens"]);
        var index = new BumpIndex(0.6, new Double3(5, 0, 0), 0.3);
        var flat = CurvedGordonMetric.Create<MinkowskiMetric, BumpIndex>(default, index, MediumVelocityField.AtRest, media, Affine3.Identity);
        var k = new Vector4d(2, 2, 0, 0);
        // From x = 1 along +x the box starts at 4: a 3-unit straight run; inside the box none.
        Assert.Equal(3, flat.FlatRunLength(new Vector4d(0, 1, 0, 0), in k), 1e-12);
        Assert.Equal(0, flat.FlatRunLength(new Vector4d(0, 5, 0, 0), in k));
        Assert.Equal(double.PositiveInfinity, flat.FlatRunLength(new Vector4d(0, 7, 0, 0), in k));
        var curved = CurvedGordonMetric.Create<KerrSchildMetric, BumpIndex>(Kerr, index, MediumVelocityField.AtRest, media, Affine3.Identity);
        Assert.Equal(0, curved.FlatRunLength(new Vector4d(0, 1, 0, 0), in k));
    }

    [Fact]
    public void NonCartesianChartsAreRefusedWithTheirFix()
    {
        var index = new BumpIndex(0.6, ChartCentre, 1.5);
        var bl = Assert.Throws<SnapshotBuildException>(() =>
            CurvedGordonMetric.Create<BoyerLindquistKerrMetric, BumpIndex>(new BoyerLindquistKerrMetric(1, 0.9), index, MediumVelocityField.AtRest,
                CurvedMediaSupport.Everywhere(), Affine3.Identity));
        Assert.Contains("KerrBL", bl.Message);
        Assert.Contains("\"type\": \"Kerr\"", bl.Message);
        Assert.Equal("metric", bl.EntityPath);
        var wormhole = Assert.Throws<SnapshotBuildException>(() => CurvedGordonValidation.RequireCartesianChart(
            new MorrisThorneMetric<EllisProfile>(new EllisProfile(1))));
        Assert.Contains("wormholes", wormhole.Message);
        var schwarzschild = Assert.Throws<SnapshotBuildException>(() => CurvedGordonValidation.RequireCartesianChart(new SchwarzschildMetric(1)));
        Assert.Contains("\"type\": \"Schwarzschild\"", schwarzschild.Message);
        // A scaled placement would change lengths between chart and scene.
        Assert.Throws<ArgumentException>(() => CurvedGordonMetric.Create<KerrSchildMetric, BumpIndex>(Kerr, index, MediumVelocityField.AtRest,
            CurvedMediaSupport.Everywhere(), Affine3.FromTrs(default, default, new Double3(2, 2, 2))));
    }

    private struct CountingSink : ISegmentSink
    {
        public int Count;
        public bool Accept(in RaySeg segment) { Count++; return true; }
    }

    [Fact]
    public void TransportThroughARotatingLensNearKerrAllocatesNothingPerRay()
    {
        SceneSnapshot snapshot = TransportHarness.Snapshot(new FieldSourceDesc
        {
            Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 2, WorldFromLocal = Affine3.Translation(new Double3(10, 0, 0)),
        });
        var velocity = new MediumVelocityField([new VelocityRegion(VelocityProfile.RigidRotation(new Double3(0, 0, 0.05), new Double3(10, 0, 0)),
            Affine3.Translation(new Double3(10, 0, 0)), FieldShapeType.SphereRadial, 2)]);
        var metric = CurvedGordonMedia.Exact(Kerr, snapshot, velocity, Affine3.Identity);
        var t = new GeodesicTransport<CurvedGordonMetric<KerrSchildMetric, FieldSystem, CurvedMedium>, DormandPrince5<RayState4>>(metric,
            new GeodesicSettings(tolerance: 1e-8, escapeRadius: 40, timeDirection: -1));
        var sink = new CountingSink();
        for (int i = 0; i < 30; i++) t.Advance(new RayState3(new Double3(5, 0.5, 0.2), Double3.UnitX), ref sink); // JIT warm-up (tiering)
        long before = GC.GetAllocatedBytesForCurrentThread();
        int steps = 0;
        for (int i = 0; i < 20; i++)
            steps += t.Advance(new RayState3(new Double3(5, -1 + 0.1 * i, 0.2), Double3.UnitX), ref sink).Steps;
        long allocated = GC.GetAllocatedBytesForCurrentThread() - before;
        _out.WriteLine($"{steps} DOPRI5 steps, {allocated} bytes allocated");
        Assert.Equal(0, allocated);
        Assert.True(steps > 20 * 10, "the rays must be integrated through the lens");
    }
}
