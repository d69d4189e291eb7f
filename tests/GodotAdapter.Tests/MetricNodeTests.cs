using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using Godot;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Godot;
using Xunit;
using static XPrimeRay.GodotAdapter.Tests.NodeTree;
using M = XPrimeRay.SceneHost.Godot.AddonNames.Metric;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>
/// MetricSource3D on the live side: the node class against the export names the mapping derives, a node tree shaped as
/// the live reader builds it (every export present, Godot's single-precision math), and frames started as
/// GrinFilmCamera starts them (<see cref="FilmFrame"/>, both backends; the Legacy backend's Godot physics is stood in
/// for by the internal geometry, which a scene without geometry never queries).
/// </summary>
public class MetricNodeTests
{
    private const string Hole = "Main/Hole (MetricSource3D)";

    /// <summary>Every export at the node's default, as LiveSceneReader delivers them (numbers and enums as double, Color in float).</summary>
    private static Dictionary<string, object?> LiveDefaults(MetricKind kind)
    {
        var props = new Dictionary<string, object?>
        {
            ["visible"] = true, ["top_level"] = false,
            [M.Type] = (double)kind, [M.Disk] = false, [M.FarBackgroundEnergy] = 1.0, [M.FarBackgroundRotation] = Double3.Zero,
            // FarBackground is a null Texture2D: a Nil Variant, which the reader skips.
        };
        foreach (MetricParameter p in MetricParameterTable.All)
            props[M.Parameter(p)] = Live(p, p.Default);
        return props;
    }

    private static object Live(MetricParameter p, MetricValue v) => p.Type switch
    {
        MetricValueType.Number => v.Number,
        MetricValueType.WholeNumber => (double)v.WholeNumber,
        MetricValueType.Boolean => v.Boolean,
        MetricValueType.Choice => (double)Convert.ToInt32(Enum.Parse(p.ChoiceType!, v.Name, ignoreCase: true)),
        MetricValueType.Color => Conversions.ToGodotColor(new Color((float)v.Color.X, (float)v.Color.Y, (float)v.Color.Z)),
        _ => string.Join(";", v.Formulas),
    };

    private static Dictionary<string, object?> With(Dictionary<string, object?> props, params (string Key, object? Value)[] changes)
    {
        foreach (var (k, v) in changes) props[k] = v;
        return props;
    }

    private static GodotNode Camera(Affine3 pose, int width = 32, int height = 32, double fov = 60) =>
        Node("Camera", "Camera3D", pose, AddonNames.GrinFilmCamera, Props(("fov", fov), ("FilmWidth", (double)width), ("FilmHeight", (double)height)));

    private static GodotNode Scene(Dictionary<string, object?> metric, Affine3? metricPose, params GodotNode[] others) =>
        Node("Main", "Node3D", children: [Node("Hole", "Node3D", metricPose, AddonNames.MetricSource3D, metric), .. others]);

    /// <summary>A Godot camera pose at <paramref name="eye"/> looking along <paramref name="forward"/> (its −Z) with <paramref name="up"/>.</summary>
    private static Affine3 Pose(Double3 eye, Double3 forward, Double3 up)
    {
        Double3 back = -forward.Normalized();
        Double3 right = Double3.Cross(up, back).Normalized();
        return Affine3.FromColumns(right, Double3.Cross(back, right), back, eye);
    }

    [Fact]
    public void EveryNameTheMappingReadsIsAnExportOfTheNodeOfItsParametersType()
    {
        Type node = typeof(XPrimeRay.Addon.MetricSource3D);
        var exports = node.GetProperties().Where(p => p.GetCustomAttribute<ExportAttribute>() is not null).ToDictionary(p => p.Name);
        Assert.Equal(M.All.OrderBy(n => n, StringComparer.Ordinal), exports.Keys.OrderBy(n => n, StringComparer.Ordinal)); // none missing, none unread
        foreach (MetricParameter p in MetricParameterTable.All)
        {
            Type expected = p.Type switch
            {
                MetricValueType.Number => typeof(double),
                MetricValueType.WholeNumber => typeof(int),
                MetricValueType.Boolean => typeof(bool),
                MetricValueType.Choice => p.ChoiceType!,
                MetricValueType.Color => typeof(Color),
                _ => typeof(string),
            };
            Assert.True(exports[M.Parameter(p)].PropertyType == expected, $"{M.Parameter(p)} ({p.Key}) is {exports[M.Parameter(p)].PropertyType.Name}, not {expected.Name}");
        }
        Assert.Equal(typeof(MetricKind), exports[M.Type].PropertyType);
        Assert.Equal(typeof(Texture2D), exports[M.FarBackground].PropertyType);
        Assert.Equal(typeof(Vector3), exports[M.FarBackgroundRotation].PropertyType);
        Assert.NotNull(node.GetCustomAttribute<GlobalClassAttribute>());
        Assert.Equal(AddonNames.MetricSource3D, node.Name);
    }

    [Fact]
    public void TheLiveReaderAsksTheMetricNodeForEveryExport()
    {
        var names = LivePropertyNames.ForNode("Node3D", AddonNames.MetricSource3D, spatial: true).ToHashSet();
        Assert.Superset(M.All.ToHashSet(), names);
        Assert.Contains("visible", names);
    }

    [Theory]
    [InlineData(MetricKind.Minkowski)]
    [InlineData(MetricKind.Schwarzschild)]
    [InlineData(MetricKind.Kerr)]
    [InlineData(MetricKind.KerrBL)]
    [InlineData(MetricKind.Ellis)]
    [InlineData(MetricKind.Interstellar)]
    public void ALiveNodeWithEveryExportAtItsDefaultIsTheDefaultMetricWithoutWarnings(MetricKind kind)
    {
        // The live reader reads every export, including those of other metric types: at their defaults they are not "given".
        SceneDescription d = GodotSnapshotBuilder.DescribeGodotScene(Scene(LiveDefaults(kind), null), out var warnings);
        Assert.DoesNotContain(warnings, w => w.Contains("MetricSource3D"));
        Assert.Equal(new MetricDesc { Kind = kind, Placement = d.Metric!.Placement }, d.Metric);
    }

    [Fact]
    public void TheLiveTreeAndTheTscnOfTheSameNodeMapAlike()
    {
        // Values exactly representable in single precision, so the live Color and the .tscn text hold the same numbers.
        var live = With(LiveDefaults(MetricKind.Interstellar), (M.Parameter(InterstellarParameters.HalfLength), 0.5), (M.Parameter(ObserverParameters.Kind), 2.0),
            (M.Parameter(ObserverParameters.OrbitRadius), 12.0), (M.Disk, true), (M.Parameter(DiskParameters.Coloring), 1.0),
            (M.Parameter(DiskParameters.OuterColor), new GodotColor(0.25, 0.5, 0.75)), (M.Parameter(GeodesicParameters.ProjectEvery), 0.0),
            (M.Parameter(KerrParameters.Spin), 0.3)); // Spin does not apply to a wormhole
        var pose = Affine3.Translation(new Double3(1, 2, 3)).Compose(Affine3.RotationY(Math.PI / 2));
        SceneDescription fromLive = GodotSnapshotBuilder.DescribeGodotScene(Scene(live, pose), out var liveWarnings);
        string tscn = """
            [gd_scene format=3]
            [ext_resource type="Script" path="res://addons/xprimeray/MetricSource3D.cs" id="1"]
            [node name="Main" type="Node3D"]
            [node name="Hole" type="Node3D" parent="."]
            transform = Transform3D(6.123233995736766E-17, 0, 1, 0, 1, 0, -1, 0, 6.123233995736766E-17, 1, 2, 3)
            script = ExtResource("1")
            Type = 5
            HalfLength = 0.5
            Observer = 2
            OrbitRadius = 12.0
            Disk = true
            DiskColoring = 1
            DiskOuterColor = Color(0.25, 0.5, 0.75, 1)
            ProjectEvery = 0
            Spin = 0.3
            """;
        SceneDescription fromTscn = TscnSceneLoader.LoadFromString(tscn, "/virtual/m.tscn", out var tscnWarnings);
        Assert.Equal(fromTscn.Metric, fromLive.Metric);
        Assert.Equal(tscnWarnings.Where(w => w.Contains("MetricSource3D")), liveWarnings.Where(w => w.Contains("MetricSource3D")));
        Assert.Single(liveWarnings, w => w.StartsWith(Hole + ": Spin applies only to Kerr and KerrBL metrics", StringComparison.Ordinal));
        Assert.Equal((0.5, ObserverKind.Circular, 12.0, 0), (fromLive.Metric!.HalfLength, fromLive.Metric.Observer, fromLive.Metric.OrbitRadius, fromLive.Metric.ProjectEverySteps));
    }

    [Fact]
    public void ANodeTurnedByGodotsSinglePrecisionMathIsARigidPlacement()
    {
        var parent = new Transform3D(new Basis(Vector3.Up, 0.6f), new Vector3(0, 3, 0));
        var child = new Transform3D(new Basis(new Vector3(1, 2, 3).Normalized(), 0.8f), new Vector3(2, 0, -1));
        Transform3D global = parent * child; // oracle: Godot's global transform, in its own float math
        var root = Node("Main", "Node3D", children: Node("Rig", "Node3D", Conversions.ToAffine3(parent), children:
            Node("Hole", "Node3D", Conversions.ToAffine3(child), AddonNames.MetricSource3D, LiveDefaults(MetricKind.Kerr))));
        Affine3 p = GodotSnapshotBuilder.DescribeGodotScene(root, out _).Metric!.Placement;
        Assert.True(MetricPlacement.IsRigid(p));
        // Float rounding of the composed basis: a few 1e-7; the spin axis keeps the node's +Y direction.
        Assert.True((Conversions.ToDouble3(global.Basis.Y).Normalized() - p.TransformVector(Double3.UnitZ)).Length() < 1e-6);
        Assert.True((Conversions.ToDouble3(global.Origin) - p.T).Length() < 1e-6);

        var scaled = new Transform3D(child.Basis * Basis.FromScale(new Vector3(1, 1.001f, 1)), child.Origin); // the node's own scale
        var bad = Node("Main", "Node3D", children: Node("Hole", "Node3D", Conversions.ToAffine3(scaled), AddonNames.MetricSource3D, LiveDefaults(MetricKind.Kerr)));
        var e = Assert.Throws<GodotSceneException>(() => GodotSnapshotBuilder.DescribeGodotScene(bad, out _));
        Assert.Equal(Hole, e.Errors.Single().Node);
        Assert.StartsWith("its global transform scales its axes by (1, 1.001, 1)", e.Errors.Single().Problem);
    }

    private static FilmFrameSettings Settings => new(new FrameBudgets(), Threads: 2);

    private static FilmBandsFactory LegacyStandIn => (s, film, overlay) => FilmFrame.LegacyBands(s, new BVHGeometryQueryProvider(s), film, overlay);

    private static RendererCore.Film.FilmBuffer Render(GodotNode root, FilmBandsFactory bands)
    {
        FilmFrame frame = FilmFrame.TryStart(root, "Main", Settings, bands, out _, out string? error) ?? throw new Xunit.Sdk.XunitException(error);
        while (!frame.Orchestrator.IsComplete) frame.Orchestrator.RenderStep();
        return frame.Orchestrator.Film;
    }

    [Fact]
    public void AMetricSceneWithoutGeometryRendersThroughBothBackendsAlike()
    {
        var kerr = With(LiveDefaults(MetricKind.Kerr), (M.Parameter(KerrParameters.Spin), 0.9), (M.Disk, true));
        Double3 eye = new(0, 6, 40);
        GodotNode root = Scene(kerr, null, Camera(Pose(eye, -eye, new Double3(0, 1, 0)), 40, 24, 40));
        var core = Render(root, FilmFrame.CoreBands);
        var legacy = Render(root, LegacyStandIn);
        // Oracle: the backends differ only in where Pass-2 runs, so the images are identical (see AdapterHelperTests).
        Assert.Equal(core.Radiance, legacy.Radiance);
        Assert.Equal(core.Termination, legacy.Termination);
        Assert.Equal(core.Height, core.RowsDone);
        // The frame saw the hole: its shadow, the disk and the sky.
        Assert.Contains((byte)TerminationCode.Horizon, core.Termination);
        Assert.Contains((byte)TerminationCode.Hit, core.Termination);
        Assert.Contains((byte)TerminationCode.Escaped, core.Termination);
    }

    [Theory]
    [InlineData(0)]
    [InlineData(90)]
    public void TheDiskLiesInThePlaneNormalToTheNodesPlusY(double tiltDegrees)
    {
        // Seen from the spin axis, an axisymmetric hole and disk look the same turned about the view: the disk's image is
        // as tall as it is wide. Seen from within its plane (along the node's +Z), a thin disk shows no face, only the
        // thin lensed images of its far side, so it covers a fraction of the film it covers face-on.
        var node = Affine3.RotationX(tiltDegrees * Math.PI / 180);
        Double3 axis = node.Column(1), side = node.Column(2);
        var kerr = With(LiveDefaults(MetricKind.Kerr), (M.Parameter(KerrParameters.Spin), 0.6), (M.Disk, true));
        (int Count, int W, int H) Hits(Double3 eye, Double3 up)
        {
            var film = Render(Scene(kerr, node, Camera(Pose(eye, -eye, up), 48, 48, 70)), FilmFrame.CoreBands);
            int[] hits = Enumerable.Range(0, film.Termination.Length).Where(i => film.Termination[i] == (byte)TerminationCode.Hit).ToArray();
            Assert.NotEmpty(hits);
            return (hits.Length, hits.Max(i => i % 48) - hits.Min(i => i % 48) + 1, hits.Max(i => i / 48) - hits.Min(i => i / 48) + 1);
        }
        var faceOn = Hits(40 * axis, side);
        var edgeOn = Hits(40 * side, axis);
        // Measured at either tilt: face-on 1028 disk pixels in a 38×38 box, edge-on 100 in a 15×16 box.
        Assert.True(Math.Abs(faceOn.W - faceOn.H) <= 1 && faceOn.W > 30, $"face-on disk image {faceOn.W}×{faceOn.H} pixels");
        Assert.True(edgeOn.Count * 4 < faceOn.Count, $"edge-on {edgeOn.Count} disk pixels, face-on {faceOn.Count}");
    }

    [Fact]
    public void ACameraInsideTheHorizonIsReportedAndStartsNoFrameWithEitherBackend()
    {
        GodotNode root = Scene(LiveDefaults(MetricKind.Kerr), null, Camera(Pose(new Double3(0, 0, 1.2), new Double3(0, 0, -1), new Double3(0, 1, 0))));
        foreach (FilmBandsFactory bands in new[] { FilmFrame.CoreBands, LegacyStandIn })
        {
            Assert.Null(FilmFrame.TryStart(root, "Main", Settings, bands, out _, out string? error));
            Assert.Contains("is inside the Kerr horizon", error);
            Assert.EndsWith("move the camera out", error);
        }
    }

    [Fact]
    public void SceneErrorsStartNoFrameAndNameTheNodes()
    {
        GodotNode two = Node("Main", "Node3D", children:
        [
            Node("A", "Node3D", null, AddonNames.MetricSource3D, LiveDefaults(MetricKind.Kerr)),
            Node("B", "Node3D", null, AddonNames.MetricSource3D, LiveDefaults(MetricKind.Ellis)),
        ]);
        Assert.Null(FilmFrame.TryStart(two, "Main", Settings, FilmFrame.CoreBands, out _, out string? error));
        Assert.Equal("Main/B (MetricSource3D): a scene has at most one metric, but this one has 2 MetricSource3D nodes: Main/A (MetricSource3D), Main/B (MetricSource3D) — delete or hide all but one", error);
    }

    [Fact]
    public void CheckSceneListsMetricProblemsBesideTheSummary()
    {
        var bad = With(LiveDefaults(MetricKind.Kerr), (M.Parameter(SchwarzschildParameters.Mass), -2.0), (M.Disk, true));
        SceneCheckReport r = SceneCheck.Run(Scene(bad, null, Camera(Pose(new Double3(0, 0, 1.5), new Double3(0, 0, -1), new Double3(0, 1, 0)))), "Main");
        Assert.Equal("0 field(s), 0 object(s), a Kerr metric with a disk, film 32x32.", r.Summary);
        Assert.Contains(Hole + ": Mass must be greater than 0 (got -2); using the default 1 — use a positive value", r.Warnings);
        Assert.Contains(r.Errors, e => e.Contains("is inside the Kerr horizon"));

        var contradictory = With(LiveDefaults(MetricKind.Kerr), (M.Parameter(KerrParameters.Spin), 1.2));
        r = SceneCheck.Run(Scene(contradictory, null), "Main");
        Assert.Equal("the scene cannot be rendered:", r.Summary);
        Assert.Equal(Hole + ": Spin 1.2 exceeds the mass 1 (a naked singularity) — use |spin| ≤ mass", r.Errors.Single());
    }
}
