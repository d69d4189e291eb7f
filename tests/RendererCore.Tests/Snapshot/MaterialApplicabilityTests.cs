using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Snapshot;

/// <summary>Mirrors and dielectrics where they cannot work are errors naming the object and the fix, never ignored.</summary>
public class MaterialApplicabilityTests
{
    private static SceneDescription Ball(MaterialKind kind) => new()
    {
        Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 1 }],
        Materials = [new MaterialDesc(), new MaterialDesc { Name = "glass", Kind = kind }],
    };

    [Theory]
    [InlineData(MaterialKind.Mirror)]
    [InlineData(MaterialKind.Dielectric)]
    public void SpecularMaterialsInAMetricSceneAreRefused(MaterialKind kind)
    {
        var e = Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(Ball(kind) with { Metric = new MetricDesc() }));
        Assert.Contains("objects/ball", e.Message);
        Assert.Contains("metric", e.Message);
    }

    [Fact]
    public void SpecularMaterialsWithTheAnalyticBendAreRefused()
    {
        var scene = Ball(MaterialKind.Mirror) with { Render = new RenderSettingsDesc { Transport = TransportMode.AnalyticBend } };
        Assert.Contains("analytic bend", Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(scene)).Message);
    }

    [Fact]
    public void ADielectricOverlappingAFieldIsRefused()
    {
        var scene = Ball(MaterialKind.Dielectric) with { Fields = [new FieldSourceDesc { Path = "fields/lens", ROuter = 2 }] };
        var e = Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(scene));
        Assert.Contains("fields/lens", e.Message);
    }

    [Fact]
    public void DiffuseAndEmissiveWorkEverywhere()
    {
        SnapshotBuilder.Build(Ball(MaterialKind.Emissive) with { Metric = new MetricDesc() });
        SnapshotBuilder.Build(Ball(MaterialKind.Dielectric) with { Fields = [new FieldSourceDesc { Path = "fields/far", WorldFromLocal = Affine3.Translation(new Double3(5, 0, 0)) }] });
    }
}
