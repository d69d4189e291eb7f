using System;
using System.Collections.Generic;
using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Tests.Support;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.GpuBackend.Tests.Traversal;

/// <summary>
/// The device BLAS traversal (<see cref="BlasTraversal"/>, run as <see cref="BlasHitKernel"/> on the test device) against a
/// brute-force oracle: every triangle tested with <see cref="WatertightTriangle.Intersect(Double3, Double3, TriangleMesh, int, double, out double, out double, out double)"/>,
/// smallest t kept, lowest index among equal t. Tolerance: none. The traversal runs the same slab and triangle arithmetic as
/// the CPU, the pad makes box culling conservative, and on ILGPU's CPU accelerator the IEEE operations are the .NET JIT's
/// (no FMA contraction), so triangle, t, u and v must be equal bit for bit (measured: 0 differences). On a CUDA card PTX may
/// contract a·b + c into FMA inside the edge functions: t, u, v may then differ in the last bits and a ray grazing a shared
/// edge may report the neighbour, which a run on a card would show here.
/// </summary>
[Collection(DeviceCollection.Name)]
public sealed class BlasTraversalTests(SharedDevice shared)
{
    [Fact]
    public void NearestHitOfRandomSegmentsOnARandomMeshIsTheBruteForceOne()
    {
        var rng = new Random(1313);
        TriangleMesh mesh = RandomMesh(rng);
        var bvh = TriangleBvh.Build(mesh);
        const int rays = 3000;
        var starts = new Double3[rays];
        var ends = new Double3[rays];
        for (int i = 0; i < rays; i++)
        {
            starts[i] = Point(rng, 3);
            // Half the segments end short of the mesh's far side (bounded segments), half cross it; every tenth aims at a grid vertex.
            Double3 target = i % 10 == 0 ? new Double3(Math.Round(rng.NextDouble() * 8) * 0.25 - 1, Math.Round(rng.NextDouble() * 8) * 0.25 - 1, 0.5) : Point(rng, 1);
            ends[i] = starts[i] + (target - starts[i]) * (i % 2 == 0 ? 1.0 : 2.5);
        }
        MeshHit[] device = RunKernel(bvh, starts, ends);
        int hits = 0;
        for (int i = 0; i < rays; i++)
        {
            bool found = BruteForce(mesh, starts[i], ends[i], out MeshHit oracle);
            Assert.Equal(found ? oracle.Triangle : -1, device[i].Triangle);
            if (!found) continue;
            hits++;
            Assert.Equal(oracle.T, device[i].T);
            Assert.Equal(oracle.U, device[i].U);
            Assert.Equal(oracle.V, device[i].V);
            Assert.True(bvh.ClosestHit(starts[i], ends[i], out MeshHit cpu) && cpu.Triangle == oracle.Triangle && cpu.T == oracle.T);
        }
        Assert.InRange(hits, rays / 5, rays - rays / 10); // both hits and misses are exercised
    }

    [Fact]
    public void AnEmptyMeshIsMissedByEverySegment()
    {
        var bvh = TriangleBvh.Build(new TriangleMesh([0f, 0, 0, 1, 0, 0, 2, 0, 0], [0, 1, 2])); // one degenerate triangle: no valid one
        MeshHit[] device = RunKernel(bvh, [new Double3(0.5, -1, 0)], [new Double3(0.5, 1, 0)]);
        Assert.Equal(-1, device[0].Triangle);
    }

    private MeshHit[] RunKernel(TriangleBvh bvh, Double3[] starts, Double3[] ends)
    {
        Accelerator accelerator = shared.Device.Accelerator;
        using var owner = new DeviceBuffers();
        DeviceBlas blas = bvh.Nodes.Length == 0 ? default : DeviceBlas.Upload(accelerator, bvh, owner);
        if (bvh.Nodes.Length == 0)
        {
            // An empty tree has no arrays to upload: the kernel still gets valid (empty) views.
            blas = new DeviceBlas { Nodes = owner.Keep(accelerator.Allocate1D<BlasNode>(0)).View, Corners = owner.Keep(accelerator.Allocate1D<float>(0)).View,
                SlotTriangles = owner.Keep(accelerator.Allocate1D<int>(0)).View };
        }
        using MemoryBuffer1D<Double3, Stride1D.Dense> a = accelerator.Allocate1D(starts), b = accelerator.Allocate1D(ends);
        using MemoryBuffer1D<MeshHit, Stride1D.Dense> hits = accelerator.Allocate1D<MeshHit>(starts.Length);
        var kernel = accelerator.LoadAutoGroupedStreamKernel<Index1D, DeviceBlas, ArrayView<Double3>, ArrayView<Double3>, ArrayView<MeshHit>>(BlasHitKernel.ClosestHits);
        kernel(starts.Length, blas, a.View, b.View, hits.View);
        accelerator.Synchronize();
        return hits.GetAsArray1D();
    }

    private static bool BruteForce(TriangleMesh mesh, Double3 a, Double3 b, out MeshHit hit)
    {
        hit = default;
        double best = double.PositiveInfinity;
        int bestTri = -1;
        for (int tri = 0; tri < mesh.TriangleCount; tri++)
        {
            if (!WatertightTriangle.Intersect(a, b, mesh, tri, 1.0, out double t, out double u, out double v) || t >= best) continue;
            best = t; bestTri = tri; hit = new MeshHit(tri, t, u, v); // ascending index: the first of equal t is kept
        }
        return bestTri >= 0;
    }

    /// <summary>200 random triangles in the unit cube plus an 8×8 grid of shared edges at z = 0.5 (where watertightness shows).</summary>
    private static TriangleMesh RandomMesh(Random rng)
    {
        var pos = new List<float>();
        var idx = new List<int>();
        for (int t = 0; t < 200; t++)
        {
            Double3 c = Point(rng, 1);
            double size = rng.NextDouble() < 0.2 ? 0.6 : 0.12;
            for (int k = 0; k < 3; k++)
            {
                Double3 p = c + Point(rng, size);
                pos.Add((float)p.X); pos.Add((float)p.Y); pos.Add((float)p.Z);
                idx.Add(3 * t + k);
            }
        }
        int first = pos.Count / 3;
        for (int j = 0; j <= 8; j++)
            for (int i = 0; i <= 8; i++) { pos.Add(i * 0.25f - 1); pos.Add(j * 0.25f - 1); pos.Add(0.5f); }
        for (int j = 0; j < 8; j++)
            for (int i = 0; i < 8; i++)
            {
                int v = first + j * 9 + i;
                idx.AddRange([v, v + 1, v + 10, v, v + 10, v + 9]);
            }
        return new TriangleMesh(pos.ToArray(), idx.ToArray());
    }

    private static Double3 Point(Random rng, double half) =>
        new((rng.NextDouble() * 2 - 1) * half, (rng.NextDouble() * 2 - 1) * half, (rng.NextDouble() * 2 - 1) * half);
}
