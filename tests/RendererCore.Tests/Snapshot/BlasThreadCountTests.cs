using System;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tests.Accel.Mesh;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Snapshot;

/// <summary>The thread count a render asks for bounds its BLAS builds (the builder runs sequentially at one thread).</summary>
public class BlasThreadCountTests
{
    // 2·40² = 3 200 triangles.
    private static readonly TriangleMesh Mesh = MeshTestData.BumpyGrid(new Random(7), 40);

    private static SceneDescription Scene() => new()
    {
        Meshes = [new MeshDesc { Mesh = Mesh }],
        MeshInstances = [new MeshInstanceDesc { Path = "objects/terrain" }],
    };

    [Theory]
    [InlineData(1)]
    [InlineData(3)]
    [InlineData(-1)]
    public void TheRequestedThreadCountReachesTheBlasBuild(int threads) =>
        Assert.Equal(threads, SnapshotBuilder.Entities(Scene(), threads).MaxThreads);

    [Fact]
    public void UnboundedIsTheDefault() => Assert.Equal(-1, SnapshotBuilder.Entities(Scene()).MaxThreads);

    [Theory]
    [InlineData(0)]
    [InlineData(-2)]
    public void NonsenseThreadCountsAreRefused(int threads) =>
        Assert.Throws<ArgumentOutOfRangeException>(() => SnapshotBuilder.Entities(Scene(), threads));
}
