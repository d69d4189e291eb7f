using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Collapses a packed binary <see cref="BlasNode"/> tree into a <see cref="WideBvh"/>: each wide node takes a
/// binary node's two children and repeatedly opens the interior child of largest surface area until it has
/// <see cref="WideBvh.Width"/> children or only leaves — the greedy rule of Wald et al.'s multi-branching BVHs
/// ("Getting Rid of Packets", 2008) — so the children with the highest hit probability get flattened first.
/// </summary>
/// <remarks>Deterministic (ties go to the lower child position) and sequential: it costs a few percent of the binary build.</remarks>
internal sealed class WideBvhCollapse
{
    private float[] _out = new float[WideBvh.NodeFloats * 64];
    private int _count;

    /// <summary>Builds the wide tree over <paramref name="binary"/> (non-empty), sharing the BLAS's corners and slots.</summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)] // called once per mesh
    public static unsafe WideBvh Build(ReadOnlySpan<BlasNode> binary, float[] corners, int[] slotTriangle, double scale)
    {
        var c = new WideBvhCollapse();
        c.Emit(binary, 0);
        // Copy into a pinned array whose node 0 starts on a 64-byte boundary, so every node covers four whole lines.
        int floats = WideBvh.NodeFloats * c._count;
        float[] aligned = GC.AllocateUninitializedArray<float>(floats + 16, pinned: true);
        int misalign = (int)((nuint)Unsafe.AsPointer(ref MemoryMarshal.GetArrayDataReference(aligned)) % 64);
        int baseOffset = misalign == 0 ? 0 : (64 - misalign) / sizeof(float);
        c._out.AsSpan(0, floats).CopyTo(aligned.AsSpan(baseOffset));
        return new WideBvh(aligned, baseOffset, c._count, corners, slotTriangle, scale);
    }

    private static float HalfArea(in BlasNode n)
    {
        float ex = n.MaxX - n.MinX, ey = n.MaxY - n.MinY, ez = n.MaxZ - n.MinZ;
        return ex * ey + ey * ez + ez * ex;
    }

    /// <summary>Emits the wide node for binary node <paramref name="b"/> and, depth first, its subtrees; returns its index.</summary>
    [SkipLocalsInit]
    private int Emit(ReadOnlySpan<BlasNode> binary, int b)
    {
        Span<int> kids = stackalloc int[WideBvh.Width];
        int k;
        if (binary[b].IsLeaf) { kids[0] = b; k = 1; } // a root leaf: one child
        else { kids[0] = binary[b].LeftOrFirst; kids[1] = kids[0] + 1; k = 2; }
        while (k < WideBvh.Width)
        {
            int open = -1;
            float largest = float.NegativeInfinity;
            for (int i = 0; i < k; i++)
            {
                ref readonly BlasNode n = ref binary[kids[i]];
                if (n.IsLeaf) continue;
                float area = HalfArea(n);
                if (area > largest) { largest = area; open = i; }
            }
            if (open < 0) break;
            int left = binary[kids[open]].LeftOrFirst;
            kids[open] = left;
            kids[k++] = left + 1;
        }

        int me = _count++;
        if (_out.Length < WideBvh.NodeFloats * _count) Array.Resize(ref _out, 2 * _out.Length);
        Span<float> node = _out.AsSpan(WideBvh.NodeFloats * me, WideBvh.NodeFloats);
        const int W = WideBvh.Width;
        for (int i = 0; i < W; i++)
        {
            if (i < k)
            {
                ref readonly BlasNode n = ref binary[kids[i]];
                node[i] = n.MinX; node[W + i] = n.MinY; node[2 * W + i] = n.MinZ;
                node[3 * W + i] = n.MaxX; node[4 * W + i] = n.MaxY; node[5 * W + i] = n.MaxZ;
            }
            else
            {
                node[i] = node[W + i] = node[2 * W + i] = float.PositiveInfinity;
                node[3 * W + i] = node[4 * W + i] = node[5 * W + i] = float.NegativeInfinity;
            }
        }
        node.Slice(WideBvh.ChildRow).Clear(); // empty lanes' references and the padding
        for (int i = 0; i < k; i++)
        {
            ref readonly BlasNode n = ref binary[kids[i]];
            int reference = n.IsLeaf ? WideBvh.LeafRef(n.LeftOrFirst, n.Count) : Emit(binary, kids[i]);
            // _out may have grown during the recursion: index it afresh.
            Unsafe.As<float, int>(ref _out[WideBvh.NodeFloats * me + WideBvh.ChildRow + i]) = reference; // bits, not a float value
        }
        return me;
    }
}
