using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Snapshot;

/// <summary>Interior fields and point lights where they cannot work are errors naming the entity and the fix.</summary>
public class OpticsApplicabilityTests
{
    private static readonly FieldSourceDesc Core = new() { Path = "fields/core", ROuter = 2 };

    private static SceneDescription Lens(FieldSourceDesc field) => new()
    {
        Fields = [field],
        Primitives = [new PrimitiveDesc { Path = "objects/lens", Kind = PrimitiveKind.Sphere, MaterialIndex = 1 }],
        Materials = [new MaterialDesc(), new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric, InteriorField = "fields/core" }],
    };

    [Fact]
    public void AnInteriorFieldLeavesTheSceneFieldsAndFillsItsGlass()
    {
        SceneSnapshot s = SnapshotBuilder.Build(Lens(Core));
        Assert.Equal(0, s.Fields.Count); // it bends nothing outside the glass (and so no overlap refusal)
        SceneSnapshot medium = s.InteriorOf(1)!;
        Assert.Equal(new[] { "fields/core" }, medium.Fields.Paths);
        Assert.Null(s.InteriorOf(0));
        // Default Linear curve 1 − ρ/2 with amplitude 0.1: n = 1.1 at the centre.
        Assert.Equal(1.1, medium.FieldSystem.IndexAt(default, out _), 6);
    }

    [Fact]
    public void AGordonFieldCannotFillGlass()
    {
        var e = Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(Lens(Core with { Model = MetricModel.GordonMetric })));
        Assert.Contains("fields/core", e.Message);
        Assert.Contains("\"model\": \"GRIN\"", e.Message);
    }

    [Fact]
    public void AMissingInteriorFieldIsRefused()
    {
        var e = Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(Lens(Core with { Path = "fields/other" })));
        Assert.Contains("no such field", e.Message);
        Assert.Contains("fields/other", e.Message);
    }

    [Fact]
    public void PointLightsAreRefusedWhereNoShadowRayCanStart()
    {
        var scene = new SceneDescription
        {
            Metric = new MetricDesc(),
            Light = new LightDesc { Points = [new PointLightDesc { Position = new Double3(0, 3, 0) }] },
        };
        var e = Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(scene));
        Assert.Contains("light/points", e.Message);
        Assert.Contains("directional light", e.Message);
        var bad = new SceneDescription { Light = new LightDesc { Points = [new PointLightDesc { Position = new Double3(double.NaN, 0, 0) }] } };
        Assert.Contains("light/points/0", Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(bad)).Message);
        var unbounded = new SceneDescription { Light = new LightDesc { Points = [new PointLightDesc { Range = 0 }] } };
        Assert.Contains("range > 0", Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(unbounded)).Message);
    }

    [Fact]
    public void PointLightsInAFarUniverseAreRefused()
    {
        // A far universe's surfaces are reached only through the atlas, whose rays start at the camera: its point
        // lights would light nothing (they did, silently, before this check).
        var far = new SceneDescription { Name = "ice", Light = new LightDesc { Points = [new PointLightDesc { Position = new Double3(0, 3, 0) }] } };
        var e = Assert.Throws<SnapshotBuildException>(() => AtlasSnapshot.Build(new AtlasDesc { Universes = [far] }));
        Assert.Contains("universe 1 ('ice')", e.Message);
        Assert.Contains("light.points", e.Message);
    }
}
