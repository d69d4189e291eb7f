using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Godot;
using Xunit;
using static XPrimeRay.GodotAdapter.Tests.NodeTree;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>
/// The live node's materials get their kinds by the same rule as a .tscn (GodotMaterialKinds): the live reader must ask
/// the engine for every property the rule reads, and a live tree with those values maps to the intended kinds.
/// </summary>
public class MaterialKindTests
{
    [Theory]
    [InlineData("StandardMaterial3D")]
    [InlineData("ORMMaterial3D")]
    public void TheLiveReaderAsksForEveryPropertyTheKindRuleReads(string type) =>
        Assert.Empty(GodotMaterialKinds.Properties.Except(LivePropertyNames.ForResource(type)));

    [Fact]
    public void LiveMaterialsMapToMirrorGlassAndEmitter()
    {
        GodotNode Ball(string name, params (string, object?)[] material) => Mesh(name, Res("SphereMesh", ("material", Res("StandardMaterial3D", material))));
        var root = Node("Main", "Node3D", children:
        [
            Ball("Chrome", ("metallic", 1.0), ("roughness", 0.0)),
            Ball("Glass", (GodotMaterialKinds.KindKey, "dielectric"), (GodotMaterialKinds.IorKey, 1.33)),
            Ball("Lamp", ("albedo_color", new GodotColor(0, 0, 0)), ("emission_enabled", true), ("emission", new GodotColor(1, 1, 1))),
            Ball("Matte", ("albedo_color", new GodotColor(0.5f, 0.5f, 0.5f))),
        ]);
        SceneDescription d = GodotSnapshotBuilder.DescribeGodotScene(root, out IReadOnlyList<string> warnings);
        MaterialDesc Of(string name) => d.Materials[d.Primitives.Single(p => p.Path.EndsWith("/" + name)).MaterialIndex];
        Assert.Equal(MaterialKind.Mirror, Of("Chrome").Kind);
        Assert.Equal((MaterialKind.Dielectric, 1.33), (Of("Glass").Kind, Of("Glass").Ior));
        Assert.Equal(MaterialKind.Emissive, Of("Lamp").Kind);
        Assert.Equal(MaterialKind.Diffuse, Of("Matte").Kind);
        Assert.DoesNotContain(warnings, w => w.Contains("shaded diffuse"));
    }
}
