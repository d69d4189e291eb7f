using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>.tscn triangle meshes (saved ArrayMesh surfaces, instanced glTF scenes) and panorama skies.</summary>
public class TscnMeshTests
{
    private const string Head = "[gd_scene format=3]\n\n";

    private static string Floats(params float[] v) => string.Join(", ", v.SelectMany(BitConverter.GetBytes).Select(b => b.ToString(CultureInfo.InvariantCulture)));

    /// <summary>
    /// A one-triangle surface written byte by byte in Godot 4.2+'s layout (format = version 1 | vertex | normal |
    /// tangent | tex_uv | index): the expected arrays are the values encoded, so the decoder must return them.
    /// </summary>
    [Fact]
    public void DecodesASavedArrayMeshSurface()
    {
        var vertex = new List<byte>();
        float[] p = [0, 0, -2, 0, 1, -2, 1, 0, -2]; // clockwise seen from +Z in Godot's winding: (0,0) (0,1) (1,0)
        vertex.AddRange(p.SelectMany(BitConverter.GetBytes));
        // Normal (0, 0, 1) octahedral-encodes to (0.5, 0.5) → unorm16 32768; tangent bytes follow and are ignored.
        for (int v = 0; v < 3; v++) vertex.AddRange([0x00, 0x80, 0x00, 0x80, 0, 0, 0, 0]);
        ulong format = (1UL << 35) | 1 | 2 | 4 | 16 | 4096;
        string text = Head + $$"""
            [sub_resource type="ArrayMesh" id="M"]
            _surfaces = [{
            "aabb": AABB(0, 0, -2, 1, 1, 0),
            "format": {{format}},
            "index_count": 3,
            "index_data": PackedByteArray(0, 0, 1, 0, 2, 0),
            "primitive": 3,
            "uv_scale": Vector4(0, 0, 0, 0),
            "vertex_count": 3,
            "vertex_data": PackedByteArray("{{Convert.ToBase64String(vertex.ToArray())}}"),
            "attribute_data": PackedByteArray({{Floats(0, 1, 0, 0, 1, 1)}})
            }]

            [node name="Root" type="Node3D"]
            [node name="Tri" type="MeshInstance3D" parent="."]
            mesh = SubResource("M")
            """;
        SceneDescription d = TscnSceneLoader.LoadFromString(text, "/virtual/mesh.tscn", out var warnings);
        Assert.DoesNotContain(warnings, w => !w.Contains("no Camera3D")); // these scenes have no camera on purpose
        var mesh = d.Meshes.Single().Mesh;
        Assert.Equal(p, mesh.Positions.ToArray());
        Assert.Equal(new[] { 0, 2, 1 }, mesh.Indices.ToArray()); // corners 1 and 2 swapped to counter-clockwise
        // unorm16 32768/65535 = 0.5000076: the decoded normal is (0, 0, 1) to ~1.5e-5 per component.
        for (int v = 0; v < 3; v++) Assert.True(Math.Abs(mesh.Normals[3 * v + 2] - 1) < 1e-4 && Math.Abs(mesh.Normals[3 * v]) < 1e-4);
        Assert.Equal(new float[] { 0, 1, 0, 0, 1, 1 }, mesh.Uvs.ToArray());
        Assert.Equal("objects/Root/Tri", d.MeshInstances.Single().Path);
    }

    [Fact]
    public void OldSurfaceVersionsAreReportedNotMisread()
    {
        string text = Head + """
            [sub_resource type="ArrayMesh" id="M"]
            _surfaces = [{ "format": 4097, "primitive": 3, "vertex_count": 3, "aabb": AABB(0, 0, 0, 1, 1, 1), "vertex_data": PackedByteArray(0) }]
            [node name="Root" type="Node3D"]
            [node name="Tri" type="MeshInstance3D" parent="."]
            mesh = SubResource("M")
            """;
        SceneDescription d = TscnSceneLoader.LoadFromString(text, "/virtual/mesh.tscn", out var warnings);
        Assert.Empty(d.Meshes);
        Assert.Contains(warnings, w => w.Contains("Root/Tri") && w.Contains("format version 0"));
    }

    [Fact]
    public void InstancedGlbIsImportedAndPlacedWithTheNodesWorldTransform()
    {
        string text = Head + """
            [ext_resource type="PackedScene" path="res://models/torus.glb" id="1"]
            [node name="Root" type="Node3D"]
            transform = Transform3D(1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -4)
            [node name="A" parent="." instance=ExtResource("1")]
            transform = Transform3D(2, 0, 0, 0, 2, 0, 0, 0, 2, 1, 0, 0)
            [node name="B" parent="." instance=ExtResource("1")]
            """;
        string virtualPath = SceneFileTestSupport.RepositoryFile(Path.Combine("godot", "virtual.tscn"));
        SceneDescription d = TscnSceneLoader.LoadFromString(text, virtualPath, out var warnings);
        Assert.DoesNotContain(warnings, w => !w.Contains("no Camera3D")); // these scenes have no camera on purpose
        Assert.Single(d.Meshes); // one file, imported once
        Assert.Equal(32 * 12 * 2, d.Meshes[0].Mesh.TriangleCount); // make_torus_glb.py: RING × TUBE quads
        var a = d.MeshInstances.Single(i => i.Path == "objects/Root/A");
        // Oracle: Root's translation composed with A's scale-and-shift, the glTF node being identity.
        Assert.Equal(new Double3(1 + 2 * 0.61, 0, -4), a.WorldFromLocal.TransformPoint(new Double3(0.61, 0, 0)));
        Assert.Equal(new Double3(0, 0, -4), d.MeshInstances.Single(i => i.Path == "objects/Root/B").WorldFromLocal.T);
        Assert.Equal("Gold", d.Materials[a.MaterialIndex].Name.Split(':').Last());
    }

    [Fact]
    public void PanoramaSkyBecomesAnEquirectBackground()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("project.godot"), "config_version=5\n");
        // A 2×1 little-endian PFM (scale −1): linear values taken as stored.
        var pfm = new List<byte>(Encoding.ASCII.GetBytes("PF\n2 1\n-1.0\n"));
        pfm.AddRange(new float[] { 1, 0, 0, 0, 0.5f, 0 }.SelectMany(BitConverter.GetBytes));
        File.WriteAllBytes(dir.File("sky.pfm"), pfm.ToArray());
        string Scene(string texture) => Head + $$"""
            [ext_resource type="Texture2D" path="res://{{texture}}" id="1"]
            [sub_resource type="PanoramaSkyMaterial" id="P"]
            panorama = ExtResource("1")
            energy_multiplier = 2.0
            [sub_resource type="Sky" id="S"]
            sky_material = SubResource("P")
            [sub_resource type="Environment" id="E"]
            background_mode = 2
            background_energy_multiplier = 1.5
            sky = SubResource("S")
            [node name="Root" type="Node3D"]
            [node name="Env" type="WorldEnvironment" parent="."]
            environment = SubResource("E")
            """;
        BackgroundDesc b = TscnSceneLoader.LoadFromString(Scene("sky.pfm"), dir.File("a.tscn"), out var warnings).Background;
        Assert.DoesNotContain(warnings, w => !w.Contains("no Camera3D")); // these scenes have no camera on purpose
        Assert.Equal(BackgroundKind.Equirect, b.Kind);
        Assert.Equal((2, 1), (b.ImageWidth, b.ImageHeight));
        Assert.Equal(new float[] { 1, 0, 0, 0, 0.5f, 0 }, b.ImagePixels);
        Assert.Equal(3.0, b.Intensity); // environment 1.5 × material 2

        BackgroundDesc missing = TscnSceneLoader.LoadFromString(Scene("none.hdr"), dir.File("a.tscn"), out warnings).Background;
        Assert.Equal(BackgroundKind.Celestial, missing.Kind);
        Assert.Contains(warnings, w => w.Contains("res://none.hdr") && w.Contains("cannot be loaded"));
    }
}
