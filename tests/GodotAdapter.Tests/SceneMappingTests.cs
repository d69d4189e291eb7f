using System;
using System.Collections.Generic;
using System.Linq;
using Godot;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using Xunit;
using static XPrimeRay.GodotAdapter.Tests.NodeTree;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>The node tree → SceneDescription mapping through the plain data model (no engine).</summary>
public class SceneMappingTests
{
    /// <summary>Godot's float math against the double core: see ConversionsTests for the tolerance.</summary>
    private const double Tol = 1e-5;

    private static SceneDescription Map(GodotNode root, out IReadOnlyList<string> warnings) => GodotSnapshotBuilder.DescribeGodotScene(root, out warnings);

    [Fact]
    public void FieldWorldTransformIsTheParentChainComposedAsGodotDoes()
    {
        var parentT = new Transform3D(new Basis(Vector3.Up, 0.6f).Scaled(new Vector3(2, 2, 2)), new Vector3(1, 2, 3));
        var childT = new Transform3D(new Basis(Vector3.Right, -0.4f), new Vector3(0, 0.5f, -1));
        var root = Node("Main", "Node3D", children:
            Node("Rig", "Node3D", Conversions.ToAffine3(parentT), children:
                Node("Lens", "Node3D", Conversions.ToAffine3(childT), AddonNames.FieldSource3D, Props(("ROuter", 0.7), ("Curve", 5.0)))));
        FieldSourceDesc f = Map(root, out _).Fields.Single();
        Assert.Equal("fields/Main/Rig/Lens", f.Path);
        Assert.Equal(FieldCurveType.Luneburg, f.Curve);
        Assert.Equal(0.7, f.ROuter);
        var p = new Vector3(0.2f, -0.3f, 0.4f);
        Vector3 expected = parentT * childT * p; // oracle: Godot's own global transform
        Double3 got = f.WorldFromLocal.TransformPoint(Conversions.ToDouble3(p));
        Assert.True((Conversions.ToDouble3(expected) - got).Length() < Tol, $"{expected} vs {got.X},{got.Y},{got.Z}");
    }

    [Fact]
    public void APlainNodeBreaksTheTransformChainAndTopLevelIgnoresTheParent()
    {
        var shifted = Affine3.Translation(new Double3(10, 0, 0));
        var local = Affine3.Translation(new Double3(0, 1, 0));
        var root = Node("Main", "Node3D", shifted, children:
        [
            Node("Group", "Node", children: Node("A", "Node3D", local, AddonNames.FieldSource3D)),
            Node("B", "Node3D", local, AddonNames.FieldSource3D, Props(("top_level", true))),
            Node("C", "Node3D", local, AddonNames.FieldSource3D),
        ]);
        var fields = Map(root, out _).Fields.ToDictionary(f => f.Path, f => f.WorldFromLocal.T);
        Assert.Equal(new Double3(0, 1, 0), fields["fields/Main/Group/A"]);
        Assert.Equal(new Double3(0, 1, 0), fields["fields/Main/B"]);
        Assert.Equal(new Double3(10, 1, 0), fields["fields/Main/C"]);
    }

    [Fact]
    public void SiblingOrderDoesNotChangeTheDescription()
    {
        GodotNode[] kids =
        [
            Mesh("Zed", Res("SphereMesh", ("material", Res("StandardMaterial3D", ("albedo_color", new GodotColor(1, 0, 0)))))),
            Mesh("Alpha", Res("BoxMesh", ("material", new GodotResource("StandardMaterial3D", Props(("albedo_color", new GodotColor(0, 1, 0))), "green")))),
            Node("Mid", "Node3D", null, AddonNames.FieldSource3D),
            Node("Lens", "Node3D", null, AddonNames.FieldSource3D),
        ];
        SceneDescription a = Map(Node("Main", "Node3D", children: kids), out _);
        SceneDescription b = Map(Node("Main", "Node3D", children: kids.Reverse().ToArray()), out _);
        Assert.Equal(new[] { "objects/Main/Alpha", "objects/Main/Zed" }, a.Primitives.Select(p => p.Path));
        Assert.Equal(a.Primitives, b.Primitives);
        Assert.Equal(a.Fields, b.Fields);
        Assert.Equal(a.Materials, b.Materials);
        Assert.Equal(3, a.Materials.Count); // default + green (Alpha first by path) + red
        Assert.Equal(1, a.Primitives[0].MaterialIndex);
    }

    [Fact]
    public void PrimitiveMeshesMapToAnalyticShapesOfTheirSize()
    {
        var at = Affine3.Translation(new Double3(0, 2, 0));
        var root = Node("Main", "Node3D", children:
        [
            Mesh("Egg", Res("SphereMesh", ("radius", 0.75), ("height", 3.0)), at),
            Mesh("Box", Res("BoxMesh", ("size", new Double3(2, 4, 6))), at),
            Mesh("Floor", Res("PlaneMesh", ("size", new GodotVector2(10, 4))), at),
        ]);
        var prims = Map(root, out var warnings).Primitives.ToDictionary(p => p.Path);
        Assert.DoesNotContain(warnings, w => w.Contains("Mesh"));
        PrimitiveDesc egg = prims["objects/Main/Egg"], box = prims["objects/Main/Box"], floor = prims["objects/Main/Floor"];
        Assert.Equal(PrimitiveKind.Sphere, egg.Kind);
        // Unit sphere → Godot's SphereMesh: semi-axes radius, height/2, radius.
        Assert.Equal(new Double3(0.75, 2, 0), egg.WorldFromLocal.TransformPoint(new Double3(1, 0, 0)));
        Assert.Equal(new Double3(0, 3.5, 0), egg.WorldFromLocal.TransformPoint(new Double3(0, 1, 0)));
        // Unit cube (half-extent 0.5) → BoxMesh size.
        Assert.Equal(PrimitiveKind.Box, box.Kind);
        Assert.Equal(new Double3(1, 4, 3), box.WorldFromLocal.TransformPoint(new Double3(0.5, 0.5, 0.5)));
        // PlaneMesh: a finite 10×4 quad in y = 0, a box 1/1000 of its larger side thick.
        Assert.Equal(PrimitiveKind.Box, floor.Kind);
        Assert.Equal(new Double3(5, 2 + 0.005, 2), floor.WorldFromLocal.TransformPoint(new Double3(0.5, 0.5, 0.5)));
    }

    [Fact]
    public void UnsupportedMeshesAndNodesAreNamedInWarnings()
    {
        var root = Node("Main", "Node3D", children:
        [
            Mesh("Ship", Res("ArrayMesh")),  // no surfaces
            Mesh("Pipe", Res("CylinderMesh")),
            Node("Spot", "SpotLight3D"),
            Node("Probe", "Node3D", null, AddonNames.FieldProbe3D),
        ]);
        SceneDescription d = Map(root, out var warnings);
        Assert.Empty(d.Primitives);
        Assert.Contains(warnings, w => w.Contains("Main/Ship") && w.Contains("no surfaces"));
        Assert.Contains(warnings, w => w.Contains("Main/Pipe") && w.Contains("CylinderMesh"));
        Assert.Contains(warnings, w => w.Contains("Main/Spot") && w.Contains("SpotLight3D"));
        Assert.DoesNotContain(warnings, w => w.Contains("Probe"));
    }

    [Fact]
    public void InvisibleSubtreesAreSkipped()
    {
        var root = Node("Main", "Node3D", children:
            Node("Hidden", "Node3D", props: Props(("visible", false)), children: Mesh("Ball", Res("SphereMesh"))));
        Assert.Empty(Map(root, out _).Primitives);
    }

    [Fact]
    public void FilmCameraSuppliesTheCameraFilmAndSettings()
    {
        var pose = new Transform3D(new Basis(Vector3.Up, 0.5f), new Vector3(0, 1, 5));
        var root = Node("Main", "Node3D", children:
        [
            Node("Other", "Camera3D", props: Props(("current", true), ("fov", 30.0))),
            Node("Film", "Camera3D", Conversions.ToAffine3(pose), AddonNames.GrinFilmCamera,
                Props(("fov", 40.0), ("FilmWidth", 200.0), ("FilmHeight", 100.0), ("SamplesPerPixel", 4.0), ("Integrator", 4.0), ("MaxSteps", 123.0))),
        ]);
        SceneDescription d = Map(root, out _);
        Assert.Equal((200, 100, 4, 40.0), (d.Camera.Width, d.Camera.Height, d.Camera.SamplesPerPixel, d.Camera.FovYDegrees));
        Assert.Equal(XPrimeRay.RendererCore.Integrators.IntegratorKind.DOPRI5, d.Render.Integrator);
        Assert.Equal(123, d.Render.MaxSteps);
        Double3 fwd = d.Camera.WorldFromCamera.TransformVector(new Double3(0, 0, -1));
        Assert.True((Conversions.ToDouble3(-pose.Basis.Z) - fwd).Length() < Tol);
    }

    [Fact]
    public void KeepWidthFovIsHorizontal()
    {
        // With keep_aspect = KEEP_WIDTH, tan(fovY/2) = tan(fovX/2)·H/W.
        var root = Node("Main", "Node3D", children:
            Node("Cam", "Camera3D", null, AddonNames.GrinFilmCamera, Props(("fov", 90.0), ("keep_aspect", 0.0), ("FilmWidth", 400.0), ("FilmHeight", 200.0))));
        double fovY = Map(root, out _).Camera.FovYDegrees;
        Assert.Equal(0.5, Math.Tan(fovY * Math.PI / 360), 12);
    }

    [Fact]
    public void DirectionalLightShinesAlongMinusZWithLinearColour()
    {
        var t = new Transform3D(new Basis(Vector3.Right, -0.9f), default);
        var root = Node("Main", "Node3D", children:
            Node("Sun", "DirectionalLight3D", Conversions.ToAffine3(t), props: Props(("light_color", new GodotColor(0.5, 1, 0)), ("light_energy", 2.0))));
        LightDesc l = Map(root, out _).Light;
        Assert.True((Conversions.ToDouble3(-t.Basis.Z) - l.Direction).Length() < Tol);
        // sRGB 0.5 decodes to 0.214041 (IEC 61966-2-1); 1 and 0 are fixed points.
        Assert.Equal(0.214041, l.Color.X, 6);
        Assert.Equal((1.0, 0.0), (l.Color.Y, l.Color.Z));
        Assert.Equal(2.0, l.Intensity);
    }

    [Fact]
    public void OmniLightIsAPointLightWithGodotsAttenuation()
    {
        var t = Affine3.FromTrs(new Double3(1, 2, 3), new Double3(10, 20, 30), Double3.One);
        var root = Node("Main", "Node3D", children:
            Node("Lamp", "Node3D", children: Node("Bulb", "OmniLight3D", t, props: Props(("light_color", new GodotColor(1, 0.5, 0)),
                ("light_energy", 4.0), ("omni_range", 7.5), ("omni_attenuation", 2.0)))));
        LightDesc l = Map(root, out var warnings).Light;
        Assert.DoesNotContain(warnings, w => w.Contains("Bulb"));
        PointLightDesc p = Assert.Single(l.Points);
        Assert.Equal(new Double3(1, 2, 3), p.Position);
        Assert.Equal(new Double3(1, 0.214041, 0), new Double3(p.Color.X, Math.Round(p.Color.Y, 6), p.Color.Z));
        Assert.Equal((4.0, 7.5, 2.0), (p.Intensity, p.Range, p.Decay));
        // Godot lights a scene without a DirectionalLight3D by its omni lights alone.
        Assert.Equal(0, l.Intensity);
    }

    [Fact]
    public void OmniLightDefaultsAreGodots()
    {
        var root = Node("Main", "Node3D", children: [Node("Sun", "DirectionalLight3D", Affine3.Identity), Node("Bulb", "OmniLight3D", Affine3.Identity)]);
        LightDesc l = Map(root, out _).Light;
        // OmniLight3D's defaults in Godot 4.4: omni_range 5, omni_attenuation 1, light_energy 1, white.
        Assert.Equal(new PointLightDesc { Range = 5, Decay = 1 }, Assert.Single(l.Points));
        Assert.Equal(1, l.Intensity);
    }

    [Fact]
    public void OmniLightBesideAMetricIsNamedAndSkipped()
    {
        var root = Node("Main", "Node3D", children:
            [Node("Hole", "Node3D", null, AddonNames.MetricSource3D, Props()), Node("Bulb", "OmniLight3D", Affine3.Identity)]);
        SceneDescription d = Map(root, out var warnings);
        Assert.Empty(d.Light.Points);
        Assert.Contains(warnings, w => w.Contains("Main/Bulb (OmniLight3D)") && w.Contains("MetricSource3D") && w.Contains("DirectionalLight3D"));
    }

    [Fact]
    public void WorldEnvironmentCustomColourIsASolidBackground()
    {
        var env = Res("Environment", ("background_mode", 1.0), ("background_color", new GodotColor(1, 0.5, 0)), ("background_energy_multiplier", 3.0));
        var root = Node("Main", "Node3D", children: Node("Env", "WorldEnvironment", props: Props(("environment", env))));
        BackgroundDesc b = Map(root, out _).Background;
        Assert.Equal(BackgroundKind.Solid, b.Kind);
        Assert.Equal(new Double3(1, 0.214041, 0), new Double3(b.Color.X, Math.Round(b.Color.Y, 6), b.Color.Z));
        Assert.Equal(3.0, b.Intensity);
    }

    [Fact]
    public void BadEnumAndWrongTypesWarnAndFallBack()
    {
        var root = Node("Main", "Node3D", children:
            Node("Lens", "Node3D", null, AddonNames.FieldSource3D, Props(("Curve", 42.0), ("ROuter", "big"), ("Enabled", false), ("SlabY", true))));
        FieldSourceDesc f = Map(root, out var warnings).Fields.Single();
        Assert.Equal(new FieldSourceDesc().Curve, f.Curve);
        Assert.Equal(new FieldSourceDesc().ROuter, f.ROuter);
        Assert.Equal(FieldFlags.Disabled | FieldFlags.SlabY, f.Flags);
        Assert.Contains(warnings, w => w.Contains("Curve = 42"));
        Assert.Contains(warnings, w => w.Contains("ROuter") && w.Contains("number"));
    }

    [Fact]
    public void FieldGridNodeTurnsOnTheCachedGrid()
    {
        var root = Node("Main", "Node3D", children: Node("Grid", "Node", null, AddonNames.FieldGrid3D, Props(("Resolution", 24.0))));
        RenderSettingsDesc r = Map(root, out _).Render;
        Assert.True(r.UseFieldGrid);
        Assert.Equal(24, r.FieldGridResolution);
    }

    [Fact]
    public void BuildFromGodotSceneGoesThroughTheCoreBuilder()
    {
        var root = Node("Main", "Node3D", children:
        [
            Node("Lens", "Node3D", Affine3.Translation(new Double3(0, 0, -3)), AddonNames.FieldSource3D),
            Mesh("Ball", Res("SphereMesh"), Affine3.Translation(new Double3(0, 0, -6))),
        ]);
        var snapshot = GodotSnapshotBuilder.BuildFromGodotScene(root, out _);
        Assert.Equal(new[] { "fields/Main/Lens" }, snapshot.Fields.Paths);
        Assert.Equal(new[] { "objects/Main/Ball" }, snapshot.Geometry.Paths);
        // n at the field centre: 1 + amplitude·(a + b·0) with the defaults a = 1, amplitude = 0.1.
        Assert.Equal(1.1, snapshot.FieldSystem.IndexAt(new Double3(0, 0, -3), out _), 6);
    }
}
