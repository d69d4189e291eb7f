using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Snapshot;

public class SnapshotBuilderTests
{
    private static SceneDescription Scene(params string[] fieldPaths) => new()
    {
        Fields = fieldPaths.Select((p, i) => new FieldSourceDesc
        {
            Path = p, Amplitude = 0.1 * (i + 1), ROuter = 1 + i,
            WorldFromLocal = Affine3.Translation(new Double3(i, 0, 0)),
        }).ToArray(),
        Primitives =
        [
            new PrimitiveDesc { Path = "objects/b", Kind = PrimitiveKind.Sphere },
            new PrimitiveDesc { Path = "objects/a", Kind = PrimitiveKind.Plane },
            new PrimitiveDesc { Path = "objects/C", Kind = PrimitiveKind.Box, WorldFromLocal = Affine3.Translation(new Double3(0, 5, 0)) },
        ],
    };

    [Fact]
    public void EntitiesAreOrderedByOrdinalPath()
    {
        SceneSnapshot s = SnapshotBuilder.Build(Scene("fields/z", "fields/B", "fields/a"));
        // Ordinal order puts upper case before lower case ('B' < 'a' < 'z'), independent of culture and authoring order.
        Assert.Equal(new[] { "fields/B", "fields/a", "fields/z" }, s.Fields.Paths);
        Assert.Equal(new[] { "objects/C", "objects/a", "objects/b" }, s.Geometry.Paths);
        // Parameters travel with their field: fields/B was authored second (amplitude 0.2, rOuter 2).
        int o = s.Fields.ParamOffset[0];
        Assert.Equal(0.2f, (float)s.FieldParams.Get(o, PackedParamBuffer.Amplitude));
        Assert.Equal(2f, (float)s.FieldParams.Get(o, PackedParamBuffer.ROuter));
    }

    [Fact]
    public void AuthoringOrderDoesNotChangeTheIndex()
    {
        var a = SnapshotBuilder.Build(Scene("fields/z", "fields/B", "fields/a")).FieldSystem;
        var desc = Scene("fields/z", "fields/B", "fields/a");
        var b = SnapshotBuilder.Build(desc with { Fields = desc.Fields.Reverse().ToArray() }).FieldSystem;
        var p = new Double3(0.7, 0.2, -0.1);
        Assert.Equal(a.IndexAt(p, out Double3 ga), b.IndexAt(p, out Double3 gb));
        Assert.Equal(ga, gb);
    }

    [Fact]
    public void InstancesArePopulatedAndGeometryPointsAtThem()
    {
        SceneSnapshot s = SnapshotBuilder.Build(Scene("fields/a"));
        Assert.Equal(3, s.Instances.Count);
        Assert.Equal(new[] { PrimitiveKind.Box, PrimitiveKind.Plane, PrimitiveKind.Sphere }, s.Instances.Kind);
        Assert.All(s.Instances.MeshId, id => Assert.Equal(-1, id));
        Assert.Equal(new[] { 0, 1, 2 }, s.Geometry.InstanceIndex);
        // The box at y = 5 has a finite world box around its unit cube; the plane is unbounded.
        Assert.True(s.Geometry.WorldBounds[0].Contains(new Double3(0.49, 5.49, -0.49)));
        Assert.True(double.IsPositiveInfinity(s.Geometry.WorldBounds[1].Max.X));
        // LocalFromWorld inverts WorldFromLocal.
        Double3 p = s.Instances.LocalFromWorld[0].TransformPoint(s.Instances.WorldFromLocal[0].TransformPoint(new Double3(0.1, 0.2, 0.3)));
        Assert.True((p - new Double3(0.1, 0.2, 0.3)).Length() < 1e-12);
    }

    [Fact]
    public void BadFieldsAreRefusedWithTheirPath()
    {
        var bad = new SceneDescription { Fields = [new FieldSourceDesc { Path = "fields/x", RInner = 2, ROuter = 1 }] };
        var e = Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(bad));
        Assert.Contains("fields/x", e.Message);
        var singular = new SceneDescription
        {
            Fields = [new FieldSourceDesc { Path = "fields/flat", WorldFromLocal = Affine3.FromTrs(default, default, new Double3(1, 0, 1)) }],
        };
        Assert.Contains("singular", Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(singular)).Message);
    }

    [Fact]
    public void FieldRegionCoversEnabledFieldsOnly()
    {
        var desc = new SceneDescription
        {
            Fields =
            [
                new FieldSourceDesc { Path = "fields/on", ROuter = 1 },
                new FieldSourceDesc { Path = "fields/off", ROuter = 1, Flags = FieldFlags.Disabled, WorldFromLocal = Affine3.Translation(new Double3(10, 0, 0)) },
            ],
        };
        SceneSnapshot s = SnapshotBuilder.Build(desc);
        Assert.True(s.FieldRegion.Contains(new Double3(0.9, 0.9, 0.9)));
        Assert.False(s.FieldRegion.Contains(new Double3(10, 0, 0)));
        // The disabled field contributes nothing even inside its own box.
        Assert.Equal(1.0, s.FieldSystem.IndexAt(new Double3(10, 0, 0), out _));
    }
}
