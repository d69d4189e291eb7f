using System;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry.Mesh;

/// <summary>The two-level BVH provider against the brute-force provider (every instance, every triangle).</summary>
public class GeometryProviderTests
{
    [Fact]
    public void BvhProviderEqualsBruteForceOnRandomScenes()
    {
        var rng = new Random(7);
        int hits = 0, meshHits = 0, segments = 0;
        for (int scene = 0; scene < 12; scene++)
        {
            SceneSnapshot snap = SnapshotBuilder.Build(MeshSceneFactory.RandomScene(rng, 3 + rng.Next(6), 1 + rng.Next(4)));
            var bvh = new BVHGeometryQueryProvider(snap);
            var brute = new OfflineMeshQueryProvider(snap);
            for (int k = 0; k < 400; k++)
            {
                // Long random chords through the cluster and short ones that often end inside an object.
                Double3 a = MeshSceneFactory.RandomPoint(rng, 5);
                Double3 b = k % 2 == 0 ? MeshSceneFactory.RandomPoint(rng, 5) : a + MeshSceneFactory.RandomPoint(rng, 1);
                var seg = new RaySeg(a, b, 0, 0);
                segments++;
                bool h1 = bvh.ClosestHit(seg, out GeometryHit x, out _);
                bool h2 = brute.ClosestHit(seg, out GeometryHit y, out _);
                Assert.Equal(h2, h1);
                if (!h1) continue;
                hits++;
                if (x.PrimitiveId >= 0) meshHits++;
                // Both run the identical per-instance test on identical instance-space chords, so the answer is bit-identical.
                Assert.Equal((y.InstanceIndex, y.PrimitiveId, y.T, y.U, y.V), (x.InstanceIndex, x.PrimitiveId, x.T, x.U, x.V));
                Assert.Equal(y.Position, x.Position);
                Assert.Equal(y.Normal, x.Normal);
                // A chord that meets a surface is inside every capsule around itself.
                Assert.True(bvh.CapsuleTouchesSurface(seg with { RadiusBound = 1e-3 }));
                Assert.True(brute.CapsuleTouchesSurface(seg with { RadiusBound = 1e-3 }));
            }
        }
        // The test must exercise both kinds of hit.
        Assert.True(meshHits > segments / 20, $"only {meshHits} mesh hits of {segments}");
        Assert.True(hits - meshHits > segments / 50, $"only {hits - meshHits} analytic hits of {segments}");
    }

    [Fact]
    public void CapsuleTestIsConservative()
    {
        // Oracle: a chord that hits at P, moved sideways by δ, passes within δ of P; so its capsule of radius r > δ
        // touches the surface and the test must say so (for both providers), whatever the surface kind.
        var rng = new Random(11);
        int checkedCount = 0;
        for (int scene = 0; scene < 6; scene++)
        {
            SceneSnapshot snap = SnapshotBuilder.Build(MeshSceneFactory.RandomScene(rng, 4, 3));
            var bvh = new BVHGeometryQueryProvider(snap);
            var brute = new OfflineMeshQueryProvider(snap);
            for (int k = 0; k < 300; k++)
            {
                var seg = new RaySeg(MeshSceneFactory.RandomPoint(rng, 5), MeshSceneFactory.RandomPoint(rng, 5), 0, 0);
                if (!bvh.ClosestHit(seg, out _, out _)) continue;
                double delta = 0.05 * rng.NextDouble();
                Double3 side = Double3.Cross(seg.B - seg.A, MeshSceneFactory.RandomPoint(rng, 1)).Normalized() * delta;
                var moved = new RaySeg(seg.A + side, seg.B + side, 0, delta * 1.001 + 1e-9);
                Assert.True(bvh.CapsuleTouchesSurface(moved));
                Assert.True(brute.CapsuleTouchesSurface(moved));
                checkedCount++;
            }
        }
        Assert.True(checkedCount > 300);
    }

    [Fact]
    public void CapsuleFarFromEverythingTouchesNothing()
    {
        // Sanity in the other direction (the test must be able to say no): a short capsule far outside all boxes.
        SceneSnapshot snap = SnapshotBuilder.Build(MeshSceneFactory.RandomScene(new Random(5), 4, 2) with
        {
            Primitives = [new PrimitiveDesc { Path = "objects/s", Kind = PrimitiveKind.Sphere }],
        });
        var seg = new RaySeg(new Double3(40, 40, 40), new Double3(41, 40, 40), 0, 0.5);
        Assert.False(new BVHGeometryQueryProvider(snap).CapsuleTouchesSurface(seg));
        Assert.False(new OfflineMeshQueryProvider(snap).CapsuleTouchesSurface(seg));
        // Inside a sphere, away from its surface, is not touching it either.
        SceneSnapshot ball = SnapshotBuilder.Build(new SceneDescription { Primitives = [new PrimitiveDesc { Path = "objects/s", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(default, default, new Double3(3, 3, 3)) }] });
        Assert.False(new BVHGeometryQueryProvider(ball).CapsuleTouchesSurface(new RaySeg(new Double3(-0.5, 0, 0), new Double3(0.5, 0, 0), 0, 0.5)));
    }

    [Fact]
    public void SnapshotPlacesMeshInstancesInPathOrderWithOneBlasPerMesh()
    {
        SceneDescription scene = MeshSceneFactory.RandomScene(new Random(3), 5, 2);
        SceneSnapshot snap = SnapshotBuilder.Build(scene);
        Assert.Equal(scene.Meshes.Count, snap.Meshes.Length);
        string[] paths = scene.Primitives.Select(p => p.Path).Concat(scene.MeshInstances.Select(m => m.Path)).OrderBy(p => p, StringComparer.Ordinal).ToArray();
        Assert.Equal(paths, snap.Geometry.Paths);
        for (int i = 0; i < snap.Instances.Count; i++)
        {
            MeshInstanceDesc? m = scene.MeshInstances.FirstOrDefault(x => x.Path == paths[i]);
            Assert.Equal(m is null ? -1 : m.MeshIndex, snap.Instances.MeshId[i]);
            Assert.Equal(m is null ? scene.Primitives.First(p => p.Path == paths[i]).Kind : PrimitiveKind.Mesh, snap.Instances.Kind[i]);
        }
        Assert.Throws<SnapshotBuildException>(() => SnapshotBuilder.Build(scene with
        {
            MeshInstances = [new MeshInstanceDesc { Path = "objects/bad", MeshIndex = 9 }],
        }));
    }
}
