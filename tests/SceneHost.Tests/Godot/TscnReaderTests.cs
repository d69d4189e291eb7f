using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

public class TscnReaderTests
{
    private const string Head = "[gd_scene load_steps=2 format=3 uid=\"uid://abc\"]\n\n";

    private static SceneDescription Load(string text, out IReadOnlyList<string> warnings) =>
        TscnSceneLoader.LoadFromString(text, "/virtual/scene.tscn", out warnings);

    [Fact]
    public void ReadsTransformsMeshesAndAddonExports()
    {
        string text = Head + """
            [ext_resource type="Script" path="res://addons/xprimeray/FieldSource3D.cs" id="1_f"]

            [sub_resource type="SphereMesh" id="S"]
            radius = 0.25
            height = 0.5

            [node name="Root" type="Node3D"]
            transform = Transform3D(1, 0, 0, 0, 1, 0, 0, 0, 1, 10, 0, 0)

            [node name="Rig" type="Node3D" parent="."]
            transform = Transform3D(0, 0, 1, 0, 1, 0, -1, 0, 0, 0, 2, 0)

            [node name="Lens" type="Node3D" parent="Rig"]
            transform = Transform3D(1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0)
            script = ExtResource("1_f")
            Curve = 6
            ROuter = 2.0
            Expression = "1 + 0.1 * r"

            [node name="Ball" type="MeshInstance3D" parent="Rig/Lens"]
            mesh = SubResource("S")
            """;
        SceneDescription d = Load(text, out var warnings);
        FieldSourceDesc f = d.Fields.Single();
        Assert.Equal("fields/Root/Rig/Lens", f.Path);
        Assert.Equal((FieldCurveType.MaxwellFishEye, 2.0, "1 + 0.1 * r"), (f.Curve, f.ROuter, f.Expression));
        // Rig rotates +90° about Y (local +X → world −Z), so Lens's +1 on X lands at −Z; Root adds +10 on X.
        Assert.Equal(new Double3(10, 2, -1), f.WorldFromLocal.T);
        PrimitiveDesc ball = d.Primitives.Single();
        Assert.Equal("objects/Root/Rig/Lens/Ball", ball.Path);
        Assert.Equal(new Double3(10, 2.25, -1), ball.WorldFromLocal.TransformPoint(new Double3(0, 1, 0)));
        Assert.Contains(warnings, w => w.Contains("Camera3D")); // none in this scene: reported, default used
    }

    [Fact]
    public void SkipsValuesItDoesNotInterpretAcrossLines()
    {
        string text = Head + """
            ; a comment line
            [sub_resource type="Animation" id="A"]
            tracks/0/keys = {
            "times": PackedFloat32Array(0, 1),
            "values": [Vector3(0, 0, 0), Vector3(1, 1, 1)]
            }
            names = Array[StringName]([&"a", &"b"])

            [node name="Root" type="Node3D"]
            metadata/_edit_group_ = true
            path = NodePath("x/y")
            tag = ^"z"
            text = "say \"hi\"\n"
            """;
        GodotNode root = TscnTreeBuilderProbe(text);
        Assert.Equal(new GodotNodePath("x/y"), root.Get("path"));
        Assert.Equal(new GodotNodePath("z"), root.Get("tag"));
        Assert.Equal("say \"hi\"\n", root.Get("text"));
        Assert.Equal(true, root.Get("metadata/_edit_group_"));
    }

    [Fact]
    public void WarnsAboutAnInstancedGltfSceneThatIsMissing()
    {
        string text = Head + """
            [ext_resource type="PackedScene" path="res://ship.glb" id="1"]
            [node name="Root" type="Node3D"]
            [node name="Ship" parent="." instance=ExtResource("1")]
            """;
        Load(text, out var warnings);
        Assert.Contains(warnings, w => w.Contains("res://ship.glb") && w.Contains("cannot be imported") && w.Contains("Root/Ship"));
    }

    [Fact]
    public void ResPathsResolveAgainstTheFolderHoldingProjectGodot()
    {
        string dir = Path.Combine(Path.GetTempPath(), "xpr-tscn-" + System.Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(Path.Combine(dir, "scenes"));
        try
        {
            File.WriteAllText(Path.Combine(dir, "project.godot"), "config_version=5\n");
            string scene = Path.Combine(dir, "scenes", "a.tscn");
            File.WriteAllText(scene, Head + "[ext_resource type=\"Texture2D\" path=\"res://sky/pano.hdr\" id=\"1\"]\n[node name=\"Root\" type=\"Node3D\"]\ntex = ExtResource(\"1\")\n");
            GodotNode root = TscnSceneLoader.ReadTree(scene, out _);
            var tex = (GodotResource)root.Get("tex")!;
            Assert.Equal(Path.Combine(dir, "sky/pano.hdr"), tex.ResolvedPath);
        }
        finally { Directory.Delete(dir, true); }
    }

    private static GodotNode TscnTreeBuilderProbe(string text)
    {
        string path = Path.Combine(Path.GetTempPath(), "xpr-probe-" + System.Guid.NewGuid().ToString("N") + ".tscn");
        File.WriteAllText(path, text);
        try { return TscnSceneLoader.ReadTree(path, out _); }
        finally { File.Delete(path); }
    }
}
