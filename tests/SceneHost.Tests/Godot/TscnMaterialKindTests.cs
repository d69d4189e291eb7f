using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>
/// StandardMaterial3D → material kind (GodotMaterialKinds, docs/GODOT.md "Materials"): explicit metadata wins, else
/// emission on black albedo is emissive, metallic 1 with roughness 0 a mirror, the rest diffuse; what has no counterpart
/// (transparency without an index, a rough metal, a bad kind name) is shaded diffuse with a warning naming the fix.
/// </summary>
public class TscnMaterialKindTests
{
    private static (MaterialDesc Material, string[] Warnings) Map(string materialProperties)
    {
        string text = $$"""
            [gd_scene format=3]

            [sub_resource type="StandardMaterial3D" id="Mat"]
            {{materialProperties}}

            [sub_resource type="SphereMesh" id="Ball"]
            material = SubResource("Mat")

            [node name="Root" type="Node3D"]
            [node name="Ball" type="MeshInstance3D" parent="."]
            mesh = SubResource("Ball")
            """;
        SceneDescription d = TscnSceneLoader.LoadFromString(text, "/virtual/materials.tscn", out var warnings);
        return (d.Materials[d.Primitives.Single().MaterialIndex], warnings.Where(w => !w.Contains("no Camera3D")).ToArray());
    }

    [Fact]
    public void APlainMaterialIsDiffuse()
    {
        var (m, w) = Map("albedo_color = Color(1, 0, 0, 1)");
        Assert.Equal(MaterialKind.Diffuse, m.Kind);
        Assert.Equal(new Double3(1, 0, 0), m.BaseColor);
        Assert.Empty(w);
    }

    [Fact]
    public void EmissionOnABlackAlbedoIsEmissiveAndOnAColouredOneIsAddedToDiffuse()
    {
        var (glow, w1) = Map("albedo_color = Color(0, 0, 0, 1)\nemission_enabled = true\nemission = Color(1, 1, 1, 1)\nemission_energy_multiplier = 2.0");
        Assert.Equal(MaterialKind.Emissive, glow.Kind);
        Assert.Equal(new Double3(2, 2, 2), glow.Emission);
        Assert.Empty(w1);
        var (lit, _) = Map("albedo_color = Color(1, 1, 1, 1)\nemission_enabled = true\nemission = Color(1, 1, 1, 1)");
        Assert.Equal(MaterialKind.Diffuse, lit.Kind);
        Assert.Equal(new Double3(1, 1, 1), lit.Emission);
    }

    [Fact]
    public void APolishedMetalIsAMirrorAndARoughOneWarns()
    {
        var (mirror, w1) = Map("albedo_color = Color(1, 1, 1, 1)\nmetallic = 1.0\nroughness = 0.0");
        Assert.Equal(MaterialKind.Mirror, mirror.Kind);
        Assert.Equal(new Double3(1, 1, 1), mirror.BaseColor);
        Assert.Empty(w1);
        var (rough, w2) = Map("metallic = 1.0\nroughness = 0.4");
        Assert.Equal(MaterialKind.Diffuse, rough.Kind);
        Assert.Contains(w2, w => w.Contains("metallic 1 with roughness 0.4") && w.Contains("shaded diffuse"));
    }

    [Fact]
    public void MetadataMakesGlassAndTransparencyAloneWarns()
    {
        var (glass, w1) = Map("metadata/xprimeray_kind = \"dielectric\"\nmetadata/xprimeray_ior = 1.7");
        Assert.Equal((MaterialKind.Dielectric, 1.7), (glass.Kind, glass.Ior));
        Assert.Empty(w1);
        var (defaultIndex, _) = Map("metadata/xprimeray_kind = \"Dielectric\"");
        Assert.Equal((MaterialKind.Dielectric, MaterialDesc.DefaultIor), (defaultIndex.Kind, defaultIndex.Ior));
        var (clear, w2) = Map("transparency = 1\nalbedo_color = Color(1, 1, 1, 0.3)");
        Assert.Equal(MaterialKind.Diffuse, clear.Kind);
        Assert.Contains(w2, w => w.Contains("no index of refraction") && w.Contains("metadata/xprimeray_kind = \"dielectric\""));
    }

    [Fact]
    public void MetadataOverridesTheInferredKindAndBadMetadataWarns()
    {
        var (m, _) = Map("metallic = 1.0\nroughness = 0.0\nmetadata/xprimeray_kind = \"diffuse\"");
        Assert.Equal(MaterialKind.Diffuse, m.Kind);
        var (bad, w) = Map("metadata/xprimeray_kind = \"glass\"");
        Assert.Equal(MaterialKind.Diffuse, bad.Kind);
        Assert.Contains(w, x => x.Contains("\"glass\" is not a material kind"));
        var (stray, w2) = Map("metadata/xprimeray_ior = 1.4");
        Assert.Equal(MaterialKind.Diffuse, stray.Kind);
        Assert.Contains(w2, x => x.Contains("applies only with metadata/xprimeray_kind = \"dielectric\""));
    }
}
