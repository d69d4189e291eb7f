using System;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Flattening;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Traversal;

/// <summary>
/// The device Pass-2 chord test (<see cref="DeviceGeometryQuery"/> over <see cref="DeviceGeometryBuilder"/>'s flattened
/// snapshot, run as <see cref="GeometryHitKernel"/>) against the CPU's <see cref="BVHGeometryQueryProvider"/> on the bundled
/// scenes with geometry (primitives, the mesh-lens torus, a plane) and a Kerr scene given spheres and a box: 2 000 random
/// segments each, with and without a capsule radius, for the closest chord hit and the capsule-touches-surface test. Tolerance: none. The candidates are the same predicate's, the tests the
/// same code (mesh BLAS walk: see <see cref="BlasTraversalTests"/>), so hit, T, position, normal, U, V and the broadphase
/// count must be equal bit for bit on ILGPU's CPU accelerator (measured: 0 differences).
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class DeviceGeometryTests(SharedDevice shared)
{
    [Theory]
    [InlineData("box-linear")]
    [InlineData("default")]
    [InlineData("gordon")]
    [InlineData("mesh-lens")]
    [InlineData("optics")]
    [InlineData("sphere-linear")]
    [InlineData("kerr-disk")]
    public void ChordHitsOfRandomSegmentsAreTheCpuProvidersHits(string name)
    {
        SceneDescription scene = Scenes.Load(name, 8, 6);
        if (name == "kerr-disk")
            scene = scene with
            {
                Primitives =
                [
                    new PrimitiveDesc { Path = "beside", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(new Double3(0, 12, 8), default, new Double3(3, 3, 3)) },
                    new PrimitiveDesc { Path = "front", Kind = PrimitiveKind.Box, WorldFromLocal = Affine3.FromTrs(new Double3(40, -9, -4), new Double3(20, 30, 0), new Double3(4, 4, 4)) },
                ],
            };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        Assert.True(snapshot.Instances.Count > 0, $"{name} has no geometry");
        var cpu = new BVHGeometryQueryProvider(snapshot);
        RaySeg[] segments = RandomSegments(snapshot, new Random(name.Length * 7919 + name[0]), 2000);

        Accelerator accelerator = shared.Device.Accelerator;
        using var owner = new DeviceBuffers();
        DeviceGeometry geometry = DeviceGeometryBuilder.Upload(accelerator, snapshot, owner);
        using MemoryBuffer1D<RaySeg, Stride1D.Dense> segs = accelerator.Allocate1D(segments);
        using MemoryBuffer1D<GeometryHit, Stride1D.Dense> hitBuffer = accelerator.Allocate1D<GeometryHit>(segments.Length);
        using MemoryBuffer1D<int, Stride1D.Dense> countBuffer = accelerator.Allocate1D<int>(segments.Length), touchBuffer = accelerator.Allocate1D<int>(segments.Length);
        var kernel = accelerator.LoadAutoGroupedStreamKernel<Index1D, DeviceGeometry, ArrayView<RaySeg>, ArrayView<GeometryHit>, ArrayView<int>, ArrayView<int>>(GeometryHitKernel.ClosestHits);
        kernel(segments.Length, geometry, segs.View, hitBuffer.View, countBuffer.View, touchBuffer.View);
        accelerator.Synchronize();
        GeometryHit[] hits = hitBuffer.GetAsArray1D();
        int[] counts = countBuffer.GetAsArray1D(), touches = touchBuffer.GetAsArray1D();

        int found = 0, touching = 0;
        for (int i = 0; i < segments.Length; i++)
        {
            bool cpuTouches = cpu.CapsuleTouchesSurface(segments[i]);
            Assert.Equal(cpuTouches, touches[i] == 1);
            if (cpuTouches) touching++;
            bool cpuFound = cpu.ClosestHit(segments[i], out GeometryHit expected, out int cpuCandidates);
            Assert.Equal(cpuFound, counts[i] >= 0);
            Assert.Equal(cpuCandidates, counts[i] >= 0 ? counts[i] : -1 - counts[i]);
            if (!cpuFound) continue;
            found++;
            GeometryHit h = hits[i];
            Assert.Equal((expected.InstanceIndex, expected.PrimitiveId, expected.T, expected.U, expected.V), (h.InstanceIndex, h.PrimitiveId, h.T, h.U, h.V));
            Assert.Equal(expected.Position, h.Position);
            Assert.Equal(expected.Normal, h.Normal);
        }
        Assert.True(found >= segments.Length / 50, $"{name}: only {found} of {segments.Length} segments hit anything");
        Assert.True(touching > found / 2 && touching < segments.Length, $"{name}: {touching} capsules touch, {found} chords hit"); // both answers exercised
    }

    /// <summary>Segments in the finite part of the scene (the bounded instance boxes' union, grown by half), every third with a capsule radius.</summary>
    private static RaySeg[] RandomSegments(SceneSnapshot snapshot, Random rng, int n)
    {
        var tlas = FlatTlas.Of(snapshot.GeometryTLAS!.Bvh);
        Aabb3 box = tlas.SlotBoxes.Length > 0 ? tlas.SlotBoxes[0] : new Aabb3(new Double3(-1, -1, -1), new Double3(1, 1, 1));
        foreach (Aabb3 b in tlas.SlotBoxes) box = Aabb3.Union(box, b);
        Double3 c = (box.Min + box.Max) * 0.5, half = (box.Max - box.Min) * 0.75 + new Double3(1, 1, 1);
        var segments = new RaySeg[n];
        for (int i = 0; i < n; i++)
        {
            Double3 a = c + new Double3((rng.NextDouble() * 2 - 1) * half.X, (rng.NextDouble() * 2 - 1) * half.Y, (rng.NextDouble() * 2 - 1) * half.Z);
            Double3 target = c + new Double3((rng.NextDouble() * 2 - 1) * half.X, (rng.NextDouble() * 2 - 1) * half.Y, (rng.NextDouble() * 2 - 1) * half.Z) * 0.5;
            Double3 b = a + (target - a) * (0.3 + 1.5 * rng.NextDouble());
            segments[i] = new RaySeg { A = a, B = b, TraveledB = (b - a).Length(), RadiusBound = i % 3 == 0 ? 0.05 * half.X * rng.NextDouble() : 0 };
        }
        return segments;
    }
}
