using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Gordon;

/// <summary>
/// Set-up refusals of media whose 4-velocity cannot exist: static media where no static observer does (Kerr's
/// ergoregion, r ≤ 2M of Schwarzschild), flows whose ξ_t + v^i∂_i is not timelike; and what must pass.
/// </summary>
public class CurvedGordonValidationTests
{
    private static readonly KerrSchildMetric Kerr = new(1, 0.9), Schwarzschild = KerrSchildMetric.Schwarzschild(1);

    private static FieldSourceDesc Glass(string path, Double3 centre, double radius, MediumVelocityDesc? velocity = null) => new()
    {
        Path = path, Shape = FieldShapeType.SphereRadial, Curve = FieldCurveType.Expression, Expression = "1.3", ROuter = radius,
        WorldFromLocal = Affine3.Translation(centre), Velocity = velocity,
    };

    /// <summary>The lead's path: snapshot, velocities from <see cref="GordonMedium"/>, then the curved check.</summary>
    private static void Validate<TBackground>(TBackground background, params FieldSourceDesc[] fields) where TBackground : struct, IMetricField
    {
        SceneSnapshot snapshot = TransportHarness.Snapshot(fields);
        var medium = GordonMedium.From(snapshot.FieldSources, snapshot.FieldSystem);
        CurvedGordonValidation.Validate(in background, snapshot, medium.Velocity, Affine3.Identity);
    }

    private static MediumVelocityDesc Uniform(double vx) => new() { Kind = MediumVelocityKind.Uniform, Velocity = new Double3(vx, 0, 0) };

    [Fact]
    public void StaticMediumCrossingTheKerrErgoregionIsRefused()
    {
        // Box x ∈ [1.4, 2.4] on the equator: the ergosurface is at r = 2M there (horizon r₊ = 1.436).
        var e = Assert.Throws<SnapshotBuildException>(() => Validate(Kerr, Glass("fields/ring", new Double3(1.9, 0, 0), 0.5)));
        Assert.Equal("fields/ring", e.EntityPath);
        Assert.Contains("ergoregion", e.Message);
        Assert.Contains("no static observer", e.Message);
        Assert.Contains("outside Boyer–Lindquist r = 2 (", e.Message);
        Assert.Contains("g_tt ≥ 0 at (", e.Message);
        // In the Kerr–Schild chart BL r = 2M lies at Euclidean √(4M² + a²) ≈ 2.19 on the equator: a box from x = 2.1
        // still reaches into the ergoregion (r ≈ 1.90 at (2.1, 0, 0)); the message says how far is far enough.
        var near = Assert.Throws<SnapshotBuildException>(() => Validate(Kerr, Glass("fields/ring", new Double3(2.6, 0, 0), 0.5)));
        Assert.Contains("Euclidean distance of √(r² + a²) = 2.19317 from the hole", near.Message);
        Validate(Kerr, Glass("fields/ring", new Double3(2.75, 0, 0), 0.5));
    }

    [Fact]
    public void StaticMediumAboveThePoleInsideTwoMButOutsideTheErgosurfaceIsAccepted()
    {
        // Box z ∈ [1.6, 2.0], |x|, |y| ≤ 0.2: r < 2M, but the ergosurface is at ≈ 1.46 here (r₊ = 1.436 on the axis),
        // so static observers exist; the bound is exact on the axis, so the check is not the crude r > 2M.
        Validate(Kerr, Glass("fields/cap", new Double3(0, 0, 1.8), 0.2));
        // Lower it to z ∈ [1.3, 1.7]: it reaches inside the horizon.
        Assert.Throws<SnapshotBuildException>(() => Validate(Kerr, Glass("fields/cap", new Double3(0, 0, 1.5), 0.2)));
    }

    [Fact]
    public void StaticMediumInsideTwoMOfSchwarzschildIsRefused()
    {
        var e = Assert.Throws<SnapshotBuildException>(() => Validate(Schwarzschild, Glass("fields/shell", new Double3(2.5, 0, 0), 0.8)));
        Assert.Equal("fields/shell", e.EntityPath);
        Assert.Contains("reaches into r ≤ 2M of the Schwarzschild hole (M = 1), where no static observer exists (g_tt ≥ 0 at (", e.Message);
        Assert.Contains("stays outside r = 2 (the Euclidean distance from the hole)", e.Message);
        Validate(Schwarzschild, Glass("fields/shell", new Double3(3.5, 0, 0), 1.2)); // x ≥ 2.3
    }

    [Fact]
    public void FlowsThatAreNotTimelikeAreRefusedWithTheRadiusBeyondWhichTheyWouldBe()
    {
        // Outward v = 0.5 at r = 5: g(U, U) = −1 + v² + (2M/r)(1 + v)² = +0.15 — spacelike; the safe radius for
        // speeds up to 0.5 is 2M(1 + V)/(1 − V) = 6M.
        var e = Assert.Throws<SnapshotBuildException>(() => Validate(Schwarzschild, Glass("fields/jet", new Double3(5.5, 0, 0), 0.5, Uniform(0.5))));
        Assert.Contains("fields/jet", e.Message);
        Assert.Contains("is not timelike at (5, ", e.Message);
        Assert.Contains("beyond r = 6 (the Euclidean distance from the hole)", e.Message);
        // Inward at the same place U is timelike (−0.75 + 0.4·0.25 < 0), but the bound ignores direction: refused,
        // and the message says it could not be shown rather than claiming a violation.
        var inward = Assert.Throws<SnapshotBuildException>(() => Validate(Schwarzschild, Glass("fields/jet", new Double3(5.5, 0, 0), 0.5, Uniform(-0.5))));
        Assert.Contains("cannot be shown timelike", inward.Message);
        // Beyond 6M the same flow passes (box x ∈ [7, 8]: f ≤ 2/7 < 1/3).
        Validate(Schwarzschild, Glass("fields/jet", new Double3(7.5, 0, 0), 0.5, Uniform(0.5)));
    }

    [Fact]
    public void FlatBackgroundAcceptsAnySubluminalFlowAndRefusesNoChart()
    {
        Validate(new MinkowskiMetric(), Glass("fields/jet", new Double3(0.2, 0, 0), 0.5, Uniform(0.95)));
        SceneSnapshot snapshot = TransportHarness.Snapshot(Glass("fields/jet", default, 0.5));
        var e = Assert.Throws<SnapshotBuildException>(() =>
            CurvedGordonValidation.Validate(new BoyerLindquistKerrMetric(1, 0.9), snapshot, MediumVelocityField.AtRest, Affine3.Identity));
        Assert.Contains("\"type\": \"Kerr\"", e.Message);
    }

    [Fact]
    public void ExpressionBackgroundsAreSampled()
    {
        // Schwarzschild in Kerr–Schild form as formulas: the same refusal, found on the sample grid.
        string f = "2/sqrt(x^2 + y^2 + z^2)", r = "sqrt(x^2 + y^2 + z^2)";
        var metric = new ExpressionMetric([$"-1 + {f}", $"{f}*x/{r}", $"{f}*y/{r}", $"{f}*z/{r}", $"1 + {f}*x*x/({r})^2", $"{f}*x*y/({r})^2",
            $"{f}*x*z/({r})^2", $"1 + {f}*y*y/({r})^2", $"{f}*y*z/({r})^2", $"1 + {f}*z*z/({r})^2"], 2);
        var e = Assert.Throws<SnapshotBuildException>(() => Validate(metric, Glass("fields/shell", new Double3(2.5, 0, 0), 0.8)));
        Assert.Contains("17³ points", e.Message);
        Validate(metric, Glass("fields/shell", new Double3(3.5, 0, 0), 1.2));
    }

    [Fact]
    public void CachedGridSupportGrowsByOneCellAndStaysBackgroundOutside()
    {
        FieldSourceDesc lens = Glass("fields/lens", new Double3(8, 0, 0), 1) with { Expression = "1 + 0.3*exp(-r^2)" };
        SceneSnapshot exact = TransportHarness.Snapshot(lens);
        SceneSnapshot gridded = SnapshotBuilder.Build(new SceneDescription
        {
            Fields = [lens, Glass("fields/far", new Double3(-8, 0, 0), 1) with { Expression = "1.1" }],
            Render = new RenderSettingsDesc { UseFieldGrid = true, FieldGridResolution = 17 },
        });
        Aabb3 box = CurvedMediaSupport.Of(exact).Boxes[0], grown = CurvedMediaSupport.Of(gridded).Boxes[1];
        // The grid spans x ∈ [−9, 9] with 17 nodes (cells of 18/16 = 1.125 along x); the grown box is clipped to the grid.
        Assert.Equal(box.Min.X - 18.0 / 16, grown.Min.X, 1e-6);
        Assert.Equal(gridded.FieldGrid!.Bounds.Max.X, grown.Max.X);
        // Between the two media, inside the grid, the curved metric is exactly the background's.
        var hole = KerrSchildMetric.Schwarzschild(0.01);
        var k = new Vector4d(1, 1, 0, 0);
        CurvedGordonMedia.Run(hole, gridded, MediumVelocityField.AtRest, Affine3.Identity, new AccelerationAt(new Vector4d(0, 0, 0.5, 0), k,
            hole.GeodesicAcceleration(new Vector4d(0, 0, 0.5, 0), in k)));
    }

    private readonly struct AccelerationAt(Vector4d x, Vector4d k, Vector4d expected) : ICurvedGordonConsumer
    {
        public void Run<TBackground, TIndex>(CurvedGordonMetric<TBackground, TIndex, CurvedMedium> metric)
            where TBackground : struct, IMetricField where TIndex : struct, IRefractiveIndexField
        {
            Assert.Equal(typeof(FieldGridIndex), typeof(TIndex));
            Vector4d a = metric.GeodesicAcceleration(in x, in k);
            for (int mu = 0; mu < 4; mu++) Assert.Equal(expected[mu], a[mu]);
        }
    }
}
