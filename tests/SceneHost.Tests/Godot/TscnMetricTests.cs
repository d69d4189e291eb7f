using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Godot;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>MetricSource3D in a .tscn → <see cref="MetricDesc"/>: parameters through the table, placement from the node's global transform.</summary>
public class TscnMetricTests
{
    private const string Head = "[gd_scene format=3]\n\n[ext_resource type=\"Script\" path=\"res://addons/xprimeray/MetricSource3D.cs\" id=\"1_m\"]\n"
        + "[ext_resource type=\"Script\" path=\"res://addons/xprimeray/GrinFilmCamera.cs\" id=\"2_c\"]\n"
        + "[ext_resource type=\"Script\" path=\"res://addons/xprimeray/FieldSource3D.cs\" id=\"3_f\"]\n\n";

    /// <summary>Products of a few sines and cosines, composed three deep and re-orthonormalised: a few ulps.</summary>
    private const double Tol = 1e-12;

    private static SceneDescription Load(string text, out IReadOnlyList<string> warnings) =>
        TscnSceneLoader.LoadFromString(text, "/virtual/metric.tscn", out warnings);

    private static SceneFileException Fail(string text) => Assert.Throws<SceneFileException>(() => Load(text, out _));

    /// <summary>A .tscn Transform3D: the basis rows, then the origin (as Godot writes it), at full precision.</summary>
    private static string Tscn(Affine3 a) => string.Create(CultureInfo.InvariantCulture,
        $"Transform3D({a.M00:R}, {a.M01:R}, {a.M02:R}, {a.M10:R}, {a.M11:R}, {a.M12:R}, {a.M20:R}, {a.M21:R}, {a.M22:R}, {a.T.X:R}, {a.T.Y:R}, {a.T.Z:R})");

    /// <summary>A Godot camera pose at <paramref name="eye"/> looking at <paramref name="target"/> (its −Z), +Y up.</summary>
    private static Affine3 LookAt(Double3 eye, Double3 target)
    {
        Double3 back = (eye - target).Normalized();
        Double3 right = Double3.Cross(new Double3(0, 1, 0), back).Normalized();
        return Affine3.FromColumns(right, Double3.Cross(back, right), back, eye);
    }

    private static string MetricNode(string name, string parent, string properties, Affine3? transform = null) =>
        $"[node name=\"{name}\" type=\"Node3D\" parent=\"{parent}\"]\n" + (transform is { } t ? $"transform = {Tscn(t)}\n" : "")
        + "script = ExtResource(\"1_m\")\n" + properties + "\n";

    private static string Scene(string body) => Head + "[node name=\"Main\" type=\"Node3D\"]\n\n" + body;

    private static void Near(Double3 expected, Double3 actual, double tol, string what) =>
        Assert.True((expected - actual).Length() <= tol, $"{what}: expected ({expected.X:R}, {expected.Y:R}, {expected.Z:R}), got ({actual.X:R}, {actual.Y:R}, {actual.Z:R})");

    [Fact]
    public void ARotatedTranslatedKerrNodeWithADiskMapsToItsMetricPlacedByTheGlobalTransform()
    {
        Affine3 root = Affine3.RotationY(0.7).Compose(Affine3.Translation(new Double3(1, 0, 0)));
        Affine3 rig = Affine3.Translation(new Double3(0, 3, 0)).Compose(Affine3.RotationY(Math.PI / 2));
        Affine3 node = Affine3.Translation(new Double3(2, 1, -5)).Compose(Affine3.RotationX(0.4)).Compose(Affine3.RotationZ(-0.3));
        Affine3 world = root.Compose(rig).Compose(node); // oracle: Godot's global transform, composed independently of the mapper
        // The camera 50 M from the centre, 60° from the spin axis (the node's +Y), looking at the centre.
        Double3 centre = world.T, axis = world.Column(1), side = world.Column(0);
        Double3 eye = centre + 50 * (Math.Cos(Math.PI / 3) * axis + Math.Sin(Math.PI / 3) * side);
        string text = Head + $"[node name=\"Main\" type=\"Node3D\"]\ntransform = {Tscn(root)}\n\n"
            + $"[node name=\"Rig\" type=\"Node3D\" parent=\".\"]\ntransform = {Tscn(rig)}\n\n"
            + MetricNode("Hole", "Rig", """
                Spin = 0.7
                Observer = 1
                Integrator = 3
                MaxSteps = 5000
                Disk = true
                DiskInnerRadius = 4.0
                DiskOuterRadius = 15.0
                DiskColoring = 1
                DiskInnerColor = Color(1, 0.5, 0.25, 1)
                """, node)
            + $"[node name=\"Camera\" type=\"Camera3D\" parent=\".\"]\ntransform = {Tscn(root.Inverse().Compose(LookAt(eye, centre)))}\nscript = ExtResource(\"2_c\")\nFilmWidth = 64\nFilmHeight = 64\n";
        SceneDescription d = Load(text, out var warnings);
        Assert.Empty(warnings);

        MetricDesc m = d.Metric!;
        Assert.Equal((MetricKind.Kerr, 1.0, 0.7, ObserverKind.Zamo, IntegratorKind.RKF45, 5000), (m.Kind, m.Mass, m.Spin, m.Observer, m.Integrator, m.MaxSteps));
        Assert.Equal(new AccretionDiskDesc { InnerRadius = 4, OuterRadius = 15, Coloring = DiskColoring.Radius, InnerColor = new Double3(1, 0.5, 0.25) }, m.Disk);
        Assert.Equal(new MetricDesc().Tolerance, m.Tolerance); // not given: the table's default

        Affine3 p = m.Placement;
        Assert.True(MetricPlacement.IsRigid(p));
        Near(centre, p.T, Tol, "centre");
        Near(axis, p.TransformVector(Double3.UnitZ), Tol, "spin axis = node +Y");
        Near(side, p.TransformVector(Double3.UnitX), Tol, "metric +x = node +X");
        Near(-world.Column(2), p.TransformVector(Double3.UnitY), Tol, "metric +y = node −Z");

        // The camera as the metric sees it: 50 M out, 60° from the spin axis, at metric azimuth 0 (on +x).
        Double3 local = p.Inverse().TransformPoint(d.Camera.WorldFromCamera.T);
        Near(50 * new Double3(Math.Sin(Math.PI / 3), 0, Math.Cos(Math.PI / 3)), local, 1e-10, "camera in metric coordinates");
        Near((centre - eye).Normalized(), d.Camera.WorldFromCamera.TransformVector(new Double3(0, 0, -1)), 1e-12, "camera looks at the centre");
        TransportSelector.CheckCamera(m, d.Camera); // outside the horizon, with a zamo frame there: no exception
    }

    [Fact]
    public void AnUnrotatedNodeLaysTheDiskInGodotsHorizontalPlane()
    {
        MetricDesc m = Load(Scene(MetricNode("Hole", ".", "Disk = true")), out _).Metric!;
        // The documented convention: metric x, y, z = node X, −Z, Y; with identity rotation those are Godot's axes.
        Near(new Double3(0, 1, 0), m.Placement.TransformVector(Double3.UnitZ), 0, "spin axis");
        Near(new Double3(1, 0, 0), m.Placement.TransformVector(Double3.UnitX), 0, "metric +x");
        Near(new Double3(0, 0, -1), m.Placement.TransformVector(Double3.UnitY), 0, "metric +y");
        Assert.Equal(Double3.Zero, m.Placement.T);
    }

    [Fact]
    public void AbsentPropertiesAreTheTablesDefaults()
    {
        MetricDesc m = Load(Scene(MetricNode("Hole", ".", "")), out var warnings).Metric!;
        Assert.DoesNotContain(warnings, w => w.Contains("MetricSource3D"));
        Assert.Equal(new MetricDesc() with { Placement = m.Placement }, m);
        Assert.Null(m.Disk);
    }

    [Fact]
    public void BadValuesAreWarnedWithTheNodePathAndKeepTheirDefaults()
    {
        SceneDescription d = Load(Scene(MetricNode("Hole", ".", """
            Mass = -1.0
            Integrator = 0
            MaxSteps = 2.5
            Observer = 7
            Redshift = 3
            Spinn = 0.5
            """)), out var warnings);
        MetricDesc m = d.Metric!, defaults = new MetricDesc();
        Assert.Equal((defaults.Mass, defaults.Integrator, defaults.MaxSteps, defaults.Observer, defaults.Redshift), (m.Mass, m.Integrator, m.MaxSteps, m.Observer, m.Redshift));
        const string node = "Main/Hole (MetricSource3D): ";
        Assert.Contains(node + "Mass must be greater than 0 (got -1); using the default 1 — use a positive value", warnings);
        Assert.Contains(node + "Integrator must be one of RK4, RKF45, DOPRI5 (got Euler); using the default DOPRI5 — use one of RK4, RKF45, DOPRI5", warnings);
        Assert.Contains(node + "MaxSteps should be a whole number; using the default 20000", warnings);
        Assert.Contains(node + "Observer should be one of the ObserverKind values 0 (Static), 1 (Zamo), 2 (Circular); using the default static", warnings);
        Assert.Contains(node + "Redshift should be true or false; using the default true", warnings);
        Assert.Contains(node + "MetricSource3D has no property Spinn; it is ignored", warnings);
        Assert.Equal(6, warnings.Count(w => w.StartsWith(node, StringComparison.Ordinal)));
    }

    [Fact]
    public void PropertiesThatDoNotApplyAreWarnedAndIgnoredUnlessLeftAtTheirDefault()
    {
        // Ellis (4): Spin and HorizonMargin belong to other types; OrbitRadius needs a circular observer; the disk
        // values need Disk on; FarBackgroundEnergy needs a texture. Spin = 0 is its default: Godot would not store it.
        SceneDescription d = Load(Scene(MetricNode("Hole", ".", """
            Type = 4
            ThroatRadius = 2.0
            Spin = 0.5
            HorizonMargin = 0.1
            OrbitRadius = 8.0
            DiskTemperature = 5000.0
            FarBackgroundEnergy = 2.0
            """) + MetricNode("Other", ".", "Type = 4\nSpin = 0.0\nvisible = false")), out var warnings);
        Assert.Equal(new MetricDesc { Kind = MetricKind.Ellis, ThroatRadius = 2, Placement = d.Metric!.Placement }, d.Metric);
        const string node = "Main/Hole (MetricSource3D): ";
        Assert.Contains(warnings, w => w.StartsWith(node + "Spin applies only to Kerr and KerrBL metrics, not to Ellis, so it is ignored — reset it to 0, or set Type to one that uses it; Ellis uses ThroatRadius, Integrator,", StringComparison.Ordinal));
        Assert.Contains(warnings, w => w.StartsWith(node + "HorizonMargin applies only to Schwarzschild, Kerr, KerrBL and Expression metrics, not to Ellis", StringComparison.Ordinal));
        Assert.Contains(node + "OrbitRadius applies only when Observer is circular, not static, so it is ignored — reset it to 0, or set Observer to circular", warnings);
        Assert.Contains(node + "DiskTemperature applies only when Disk is on, so it is ignored — turn Disk on, or reset DiskTemperature to 8000", warnings);
        Assert.Contains(warnings, w => w.StartsWith(node + "FarBackgroundEnergy and FarBackgroundRotation apply only with a FarBackground texture", StringComparison.Ordinal));
        Assert.Equal(5, warnings.Count(w => w.Contains("MetricSource3D")));
    }

    [Fact]
    public void DiskColoursNeedTheRadiusColoringAndAFarSkyNeedsAWormhole()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("project.godot"), "config_version=5\n");
        File.WriteAllBytes(dir.File("far.pfm"), Pfm(4, 2));
        string text = Scene("[ext_resource type=\"Texture2D\" path=\"res://far.pfm\" id=\"9_far\"]\n"
            + MetricNode("Hole", ".", "Disk = true\nDiskInnerColor = Color(0.1, 0.2, 0.3, 1)\nFarBackground = ExtResource(\"9_far\")"));
        SceneDescription d = TscnSceneLoader.LoadFromString(text, dir.File("a.tscn"), out var warnings);
        Assert.Equal(new AccretionDiskDesc(), d.Metric!.Disk);
        Assert.Null(d.Metric.FarBackground);
        const string node = "Main/Hole (MetricSource3D): ";
        Assert.Contains(node + "DiskInnerColor applies only when DiskColoring is Radius, not Blackbody, so it is ignored — reset it to 1,0.9,0.6, or set DiskColoring to Radius", warnings);
        Assert.Contains(node + "FarBackground applies only to the wormholes (Ellis and Interstellar), not to Kerr, so it is ignored — clear it: no ray of this metric reaches a second side", warnings);
    }

    [Fact]
    public void AWormholesFarSideSkyIsItsPanoramaReadLikeAWorldEnvironments()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("project.godot"), "config_version=5\n");
        File.WriteAllBytes(dir.File("far.pfm"), Pfm(4, 2));
        string text = Scene("[ext_resource type=\"Texture2D\" path=\"res://far.pfm\" id=\"9_far\"]\n" + MetricNode("Throat", ".", $$"""
            Type = 5
            FarBackground = ExtResource("9_far")
            FarBackgroundEnergy = 2.5
            FarBackgroundRotation = Vector3(0.3, -1.1, 0.2)
            """));
        SceneDescription d = TscnSceneLoader.LoadFromString(text, dir.File("a.tscn"), out var warnings);
        Assert.DoesNotContain(warnings, w => w.Contains("MetricSource3D"));
        BackgroundDesc far = d.Metric!.FarBackground!;
        Assert.Equal((BackgroundKind.Equirect, 4, 2, 2.5), (far.Kind, far.ImageWidth, far.ImageHeight, far.Intensity));
        Assert.Equal(GodotEnvironmentMapping.SkyOrientation(new Double3(0.3, -1.1, 0.2)), far.WorldFromSky); // as sky_rotation (tested there)
        Assert.Equal(BackgroundKind.Celestial, d.Background.Kind); // the near side keeps the scene's own

        string missing = Scene("[ext_resource type=\"Texture2D\" path=\"res://none.png\" id=\"9_far\"]\n" + MetricNode("Throat", ".", "Type = 4\nFarBackground = ExtResource(\"9_far\")"));
        d = TscnSceneLoader.LoadFromString(missing, dir.File("b.tscn"), out warnings);
        Assert.Null(d.Metric!.FarBackground);
        Assert.Contains(warnings, w => w.StartsWith("Main/Throat (MetricSource3D): FarBackground: the panorama res://none.png cannot be loaded", StringComparison.Ordinal)
            && w.EndsWith("; the far side shows the scene's background", StringComparison.Ordinal));
    }

    [Theory]
    [InlineData("Spin = 1.5", "Spin 1.5 exceeds the mass 1 (a naked singularity)", "use |spin| ≤ mass")]
    [InlineData("Disk = true\nDiskOuterRadius = 3.0", "DiskOuterRadius (3) must exceed DiskInnerRadius (6)", "make DiskInnerRadius < DiskOuterRadius")]
    [InlineData("Type = 6", "an Expression metric needs Components", "give 10 formulas")]
    public void ContradictoryParametersAreErrorsAtTheNodesLine(string properties, string problem, string fix)
    {
        SceneFileException e = Fail(Scene("[node name=\"Pad\" type=\"Node3D\" parent=\".\"]\n\n" + MetricNode("Hole", ".", properties)));
        SceneFileError error = e.Errors.Single();
        Assert.Equal(("/virtual/metric.tscn", 11, 1, "Main/Hole (MetricSource3D)", problem), (error.File, error.Line, error.Column, error.JsonPath, error.Problem));
        Assert.StartsWith(fix, error.Fix);
        Assert.StartsWith("/virtual/metric.tscn:11:1: error: ", e.Message); // the node header, below the 3 ext_resources and Pad
    }

    [Theory]
    [InlineData(2, 2, 2, "scales its axes by (2, 2, 2)")]
    [InlineData(1, 1.01, 1, "scales its axes by (1, 1.01, 1)")]
    [InlineData(-1, 1, 1, "mirrors (a negative scale)")]
    public void AScaledOrMirroredNodeIsRefused(double sx, double sy, double sz, string how)
    {
        var scaled = Affine3.RotationY(0.3).Compose(new Affine3(sx, 0, 0, 0, sy, 0, 0, 0, sz, new Double3(0, 1, 0)));
        SceneFileError e = Fail(Scene(MetricNode("Hole", ".", "", scaled))).Errors.Single();
        Assert.Equal("Main/Hole (MetricSource3D)", e.JsonPath);
        Assert.Equal($"its global transform {how}, but a metric can only be moved and turned", e.Problem);
        Assert.StartsWith("set the node's scale (and its parents') to 1", e.Fix);
    }

    [Fact]
    public void AScaledParentOrAShearIsRefusedToo()
    {
        string scaledParent = Head + $"[node name=\"Main\" type=\"Node3D\"]\ntransform = {Tscn(new Affine3(3, 0, 0, 0, 3, 0, 0, 0, 3, default))}\n\n" + MetricNode("Hole", ".", "");
        Assert.Contains("scales its axes by (3, 3, 3)", Fail(scaledParent).Errors.Single().Problem);
        var shear = new Affine3(1, 0.2, 0, 0, 0.9797958971132712, 0, 0, 0, 1, default); // unit columns, 78° apart
        Assert.Contains("shears", Fail(Scene(MetricNode("Hole", ".", "", shear))).Errors.Single().Problem);
    }

    [Fact]
    public void ATransformAsGodotWritesItWithSixDecimalsIsARotation()
    {
        // Godot writes 6 decimals: cos 20°, sin 20° → 0.939693, 0.34202 (columns off unit length by ~4e-7).
        string text = Scene("[node name=\"Hole\" type=\"Node3D\" parent=\".\"]\ntransform = Transform3D(0.939693, -0.34202, 0, 0.34202, 0.939693, 0, 0, 0, 1, 0, 2, -10)\nscript = ExtResource(\"1_m\")\n");
        Affine3 p = Load(text, out _).Metric!.Placement;
        Assert.True(MetricPlacement.IsRigid(p));
        // The spin axis keeps the written direction exactly; its length is normalised.
        Near(new Double3(-0.34202, 0.939693, 0).Normalized(), p.TransformVector(Double3.UnitZ), 1e-15, "spin axis");
    }

    [Fact]
    public void TwoMetricNodesAreAnErrorNamingBoth()
    {
        SceneFileException e = Fail(Scene(MetricNode("A", ".", "") + "[node name=\"Group\" type=\"Node3D\" parent=\".\"]\n\n" + MetricNode("B", "Group", "Type = 4")));
        SceneFileError error = e.Errors.Single();
        Assert.Equal(("Main/Group/B (MetricSource3D)", 14), (error.JsonPath, error.Line)); // the second node's header
        Assert.Equal("a scene has at most one metric, but this one has 2 MetricSource3D nodes: Main/A (MetricSource3D), Main/Group/B (MetricSource3D)", error.Problem);
        Assert.Equal("delete or hide all but one", error.Fix);
    }

    [Fact]
    public void FieldsBesideAMetricAreKept()
    {
        SceneDescription d = Load(Scene(MetricNode("Hole", ".", "") + "[node name=\"Lens\" type=\"Node3D\" parent=\".\"]\nscript = ExtResource(\"3_f\")\n"), out _);
        Assert.NotNull(d.Metric);
        Assert.Equal("fields/Main/Lens", d.Fields.Single().Path);
    }

    [Fact]
    public void TheBlackHoleDemoLoadsAsItsCommentSays()
    {
        string path = SceneFile.SceneFileTestSupport.RepositoryFile(Path.Combine("godot", "blackhole.tscn"));
        SceneDescription d = TscnSceneLoader.Load(path, out var warnings);
        Assert.Empty(warnings);
        MetricDesc m = d.Metric!;
        Assert.Equal((MetricKind.Kerr, 1.0, 0.9, 1e-7, 200.0), (m.Kind, m.Mass, m.Spin, m.Tolerance, m.EscapeRadius));
        Assert.Equal(new AccretionDiskDesc { Temperature = 9000, Intensity = 1.2 }, m.Disk);
        // Rolled 20° about Z; the .tscn's 6 decimals leave the axis within 1e-6 of the exact roll.
        double roll = 20 * Math.PI / 180;
        Near(new Double3(-Math.Sin(roll), Math.Cos(roll), 0), m.Placement.TransformVector(Double3.UnitZ), 1e-6, "spin axis");
        Near(new Double3(0, 2, -10), m.Placement.T, 0, "centre");
        // The camera 100 M out, 10° above the unrolled disk plane: 80.6° from the rolled spin axis.
        Double3 eye = m.Placement.Inverse().TransformPoint(d.Camera.WorldFromCamera.T);
        Assert.Equal(100, eye.Length(), 4);
        Assert.Equal(Math.Acos(Math.Cos(roll) * Math.Sin(10 * Math.PI / 180)), Math.Acos(eye.Z / eye.Length()), 5);
        TransportSelector.CheckCamera(m, d.Camera);
    }

    /// <summary>A w×h PFM whose red channel is the pixel index.</summary>
    private static byte[] Pfm(int w, int h)
    {
        var bytes = new List<byte>(Encoding.ASCII.GetBytes($"PF\n{w} {h}\n-1.0\n"));
        for (int i = 0; i < w * h; i++) bytes.AddRange(new float[] { i, 0, 0 }.SelectMany(BitConverter.GetBytes));
        return bytes.ToArray();
    }
}
