using System;
using ILGPU;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>
/// The closest hit of a straight segment A→B (t ∈ [0, 1]) on a <see cref="DeviceBlas"/>, as kernel code: the walk of
/// <see cref="TriangleBvh"/>'s binary reference (near child first, the other pushed with its entry t and skipped on pop once
/// a closer hit is known; ties to the lowest triangle index), on fixed-size stacks in local memory, with the CPU's own
/// slab test (<see cref="SlabPlanes"/>) and watertight triangle test (<see cref="WatertightSegment"/>). So its answer is
/// the CPU's: the brute-force loop over every triangle, smallest t, lowest index among equal t.
/// </summary>
public static class BlasTraversal
{
    /// <summary>Stack entries: the builder bounds leaf depth by <see cref="TriangleBvh.MaxDepth"/>, and at most one sibling waits per level.</summary>
    public const int StackSize = TriangleBvh.MaxDepth;

    /// <summary>The first hit on a→b; false (and a default hit) when there is none.</summary>
    public static bool ClosestHit(in DeviceBlas blas, Double3 a, Double3 b, out MeshHit hit) => ClosestHit(in blas, a, b, out hit, out _);

    /// <summary>As above, also giving the leaf slot of the hit triangle (whose corners <see cref="Corner"/> reads).</summary>
    public static bool ClosestHit(in DeviceBlas blas, Double3 a, Double3 b, out MeshHit hit, out int hitSlot)
    {
        hit = default;
        hitSlot = -1;
        if (blas.Nodes.Length == 0) return false;
        var slab = new SlabPlanes(a, b, blas.Scale);
        var seg = new WatertightSegment(a, b);
        if (!slab.Hit(in blas.Nodes[0], 1.0, out _)) return false;
        ArrayView<int> stackNode = LocalMemory.Allocate<int>(StackSize);
        ArrayView<double> stackT = LocalMemory.Allocate<double>(StackSize);
        int sp = 0, current = 0, bestTri = -1;
        double best = 1.0, bu = 0, bv = 0;
        while (true)
        {
            BlasNode node = blas.Nodes[current];
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                {
                    if (!TestSlot(in blas, in seg, s, best, out double t, out double u, out double v)) continue;
                    int tri = blas.SlotTriangles[s];
                    if (t < best || bestTri < 0 || tri < bestTri) { best = t; bu = u; bv = v; bestTri = tri; hitSlot = s; }
                }
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = slab.Hit(in blas.Nodes[left], best, out double tl);
                bool hitR = slab.Hit(in blas.Nodes[left + 1], best, out double tr);
                if (hitL && hitR)
                {
                    bool rightFirst = tr < tl;
                    stackNode[sp] = rightFirst ? left : left + 1;
                    stackT[sp] = rightFirst ? tl : tr;
                    sp++;
                    current = rightFirst ? left + 1 : left;
                    continue;
                }
                if (hitL) { current = left; continue; }
                if (hitR) { current = left + 1; continue; }
            }
            // Pop the nearest pending sibling that could still hold a closer hit.
            bool popped = false;
            while (sp > 0 && !popped)
            {
                --sp;
                if (stackT[sp] <= best) { current = stackNode[sp]; popped = true; }
            }
            if (!popped) break;
        }
        if (bestTri < 0) return false;
        hit = new MeshHit(bestTri, best, bu, bv);
        return true;
    }

    /// <summary>
    /// Whether some triangle's exact float box, grown by <paramref name="radius"/>, meets a→b (<see cref="Aabb3.OverlapsSegment"/>):
    /// <see cref="TriangleBvh.QueryCapsule{TVisitor}"/> stopped at its first triangle, the mesh half of the capsule-touches test.
    /// </summary>
    public static bool AnyCapsule(in DeviceBlas blas, Double3 a, Double3 b, double radius)
    {
        if (blas.Nodes.Length == 0 || !blas.Nodes[0].Bounds.OverlapsSegment(a, b, radius)) return false;
        ArrayView<int> stack = LocalMemory.Allocate<int>(StackSize);
        int sp = 0, current = 0;
        while (true)
        {
            BlasNode node = blas.Nodes[current];
            bool descended = false;
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                for (int s = node.LeftOrFirst; s < end; s++)
                    if (SlotBox(in blas, s).OverlapsSegment(a, b, radius)) return true;
            }
            else
            {
                int left = node.LeftOrFirst;
                bool hitL = blas.Nodes[left].Bounds.OverlapsSegment(a, b, radius), hitR = blas.Nodes[left + 1].Bounds.OverlapsSegment(a, b, radius);
                if (hitL && hitR) { stack[sp++] = left + 1; current = left; descended = true; }
                else if (hitL) { current = left; descended = true; }
                else if (hitR) { current = left + 1; descended = true; }
            }
            if (descended) continue;
            if (sp == 0) return false;
            current = stack[--sp];
        }
    }

    /// <summary>The exact float box of the triangle in leaf slot <paramref name="slot"/> (as the CPU BLAS forms it).</summary>
    private static Aabb3 SlotBox(in DeviceBlas blas, int slot)
    {
        ArrayView<float> c = blas.Corners;
        int g = WatertightBatch.IndexOf(slot, 0);
        return new Aabb3(
            new Double3(MathF.Min(c[g], MathF.Min(c[g + 12], c[g + 24])), MathF.Min(c[g + 4], MathF.Min(c[g + 16], c[g + 28])), MathF.Min(c[g + 8], MathF.Min(c[g + 20], c[g + 32]))),
            new Double3(MathF.Max(c[g], MathF.Max(c[g + 12], c[g + 24])), MathF.Max(c[g + 4], MathF.Max(c[g + 16], c[g + 28])), MathF.Max(c[g + 8], MathF.Max(c[g + 20], c[g + 32]))));
    }

    /// <summary>Corner <paramref name="corner"/> (0‥2) of the triangle in leaf slot <paramref name="slot"/>, exactly as the mesh stores it.</summary>
    public static Double3 Corner(in DeviceBlas blas, int slot, int corner)
    {
        int g = WatertightBatch.IndexOf(slot, 3 * corner);
        return new Double3(blas.Corners[g], blas.Corners[g + 4], blas.Corners[g + 8]);
    }

    /// <summary>The watertight test of leaf slot <paramref name="slot"/>, its nine corner coordinates read from their group.</summary>
    private static bool TestSlot(in DeviceBlas blas, in WatertightSegment seg, int slot, double tMax, out double t, out double u, out double v)
    {
        ArrayView<float> c = blas.Corners;
        int g = WatertightBatch.IndexOf(slot, 0); // coordinate k lies 4·k floats further (the group's lane stride)
        return seg.IntersectCorners(c[g], c[g + 4], c[g + 8], c[g + 12], c[g + 16], c[g + 20], c[g + 24], c[g + 28], c[g + 32], tMax,
            out t, out u, out v);
    }
}
