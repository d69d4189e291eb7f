using System;
using System.Runtime.Intrinsics.X86;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Accel.Mesh;

/// <summary>
/// The four-lane watertight test against the scalar test it vectorises, lane by lane and bit for bit (the oracle
/// is the scalar code on the same floats: no tolerance), including segments through shared vertices and edges,
/// where edge functions round to zero and the batch must hand the lane to the scalar exact-edge path.
/// </summary>
public class WatertightBatchTests
{
    [Fact]
    public void EveryLaneEqualsTheScalarTest()
    {
        if (!Avx.IsSupported) return; // the batch is only called where AVX is; the scalar path is the oracle itself
        var rng = new Random(41);
        // A unit grid's triangles: vertices on integers, so segments aimed at grid points meet edges exactly.
        TriangleMesh mesh = ProceduralMeshes.Grid(3, 3);
        int slots = mesh.TriangleCount;
        float[] groups = new float[WatertightBatch.FloatsFor(slots)];
        for (int s = 0; s < slots; s++)
        {
            mesh.TryGetTriangle(s, out Double3 v0, out Double3 v1, out Double3 v2);
            Double3[] c = [v0, v1, v2];
            for (int k = 0; k < 9; k++) groups[WatertightBatch.IndexOf(s, k)] = (float)c[k / 3][k % 3];
        }
        double[] t4 = new double[12];
        int accepted = 0, exactCases = 0, rejected = 0;
        for (int i = 0; i < 20000; i++)
        {
            Double3 a = new(MeshTestData.Uniform(rng, -0.5, 3.5), MeshTestData.Uniform(rng, -0.5, 3.5), MeshTestData.Uniform(rng, 0.5, 2));
            // A third aim at a grid vertex, a third at an edge midpoint, a third anywhere.
            Double3 target = (i % 3) switch
            {
                0 => new Double3(rng.Next(4), rng.Next(4), 0),
                1 => new Double3(rng.Next(4), rng.Next(3) + 0.5, 0),
                _ => new Double3(MeshTestData.Uniform(rng, -0.5, 3.5), MeshTestData.Uniform(rng, -0.5, 3.5), MeshTestData.Uniform(rng, -0.5, 0.5)),
            };
            Double3 b = a + (target - a) * 2;
            var seg = new WatertightSegment(a, b);
            double tMax = i % 2 == 0 ? 1.0 : rng.NextDouble();
            for (int g = 0; 4 * g < slots; g++)
            {
                uint lanes = (uint)((1 << Math.Min(4, slots - 4 * g)) - 1);
                uint mask = WatertightBatch.Intersect4(seg, ref groups[WatertightBatch.GroupFloats * g], lanes, tMax,
                    ref t4[0], ref t4[4], ref t4[8]);
                for (int lane = 0; lane < 4 && 4 * g + lane < slots; lane++)
                {
                    bool scalar = seg.Intersect(ref groups[WatertightBatch.IndexOf(4 * g + lane, 0)], 4, tMax,
                        out double t, out double u, out double v);
                    Assert.Equal(scalar, (mask >> lane & 1) == 1);
                    if (!scalar) { rejected++; continue; }
                    accepted++;
                    Assert.Equal(t, t4[lane]);
                    Assert.Equal(u, t4[4 + lane]);
                    Assert.Equal(v, t4[8 + lane]);
                    if (u == 0 || v == 0 || u + v == 1) exactCases++;
                }
            }
        }
        // Hits, misses and hits exactly on edges (a barycentric weight of 0) all occur many times.
        Assert.True(accepted > 5000 && rejected > 5000 && exactCases > 1000, $"{accepted} hits, {rejected} misses, {exactCases} on edges");
    }
}
