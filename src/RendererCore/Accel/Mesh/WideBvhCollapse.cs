using System;
using System.Buffers;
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
    private readonly float[] _out; // pinned; node i at _base + NodeFloats · i
    private readonly int _base;
    private int _count;

    private unsafe WideBvhCollapse(int nodes)
    {
        // Node 0 on a 64-byte boundary, so every node covers four whole cache lines; the exact size is known
        // from a first pass, so the nodes are written once, in place.
        _out = GC.AllocateUninitializedArray<float>(WideBvh.NodeFloats * nodes + 16, pinned: true); // pinned whatever its size: _base depends on its address
        LargeArrays.Advise(_out);
        int misalign = (int)((nuint)Unsafe.AsPointer(ref MemoryMarshal.GetArrayDataReference(_out)) % 64);
        _base = misalign == 0 ? 0 : (64 - misalign) / sizeof(float);
    }

    /// <summary>Builds the wide tree over <paramref name="binary"/> (non-empty), sharing the BLAS's corner groups and slots.</summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)] // called once per mesh
    public static WideBvh Build(ReadOnlySpan<BlasNode> binary, float[] cornerGroups, int[] slotTriangle, double scale)
    {
        long[] slots = ArrayPool<long>.Shared.Rent(binary.Length);
        try
        {
            SlotRanges(binary, slots);
            var c = new WideBvhCollapse(Count(binary, slots, 0));
            c.Emit(binary, slots, 0);
            return new WideBvh(c._out, c._base, c._count, cornerGroups, slotTriangle, scale);
        }
        finally
        {
            ArrayPool<long>.Shared.Return(slots);
        }
    }

    /// <summary>
    /// The slot range [first, end) under every binary node, packed as first | end &lt;&lt; 32, in one backward pass: a packed
    /// tree stores children after their parent, and a subtree's slots run from its left child's first to its right child's end.
    /// (Walking both spines per opened node instead had cost 4 % of a build.)
    /// </summary>
    private static void SlotRanges(ReadOnlySpan<BlasNode> binary, Span<long> slots)
    {
        for (int b = binary.Length - 1; b >= 0; b--)
        {
            ref readonly BlasNode n = ref binary[b];
            slots[b] = n.IsLeaf
                ? (uint)n.LeftOrFirst | (long)(n.LeftOrFirst + n.Count) << 32
                : (slots[n.LeftOrFirst] & 0xFFFFFFFFL) | (slots[n.LeftOrFirst + 1] & ~0xFFFFFFFFL);
        }
    }

    private static float HalfArea(in BlasNode n)
    {
        float ex = n.MaxX - n.MinX, ey = n.MaxY - n.MinY, ez = n.MaxZ - n.MinZ;
        return ex * ey + ey * ez + ez * ex;
    }

    /// <summary>
    /// Subtrees with at most this many triangles become one leaf: their slots are contiguous, and one four-lane
    /// <see cref="WatertightBatch"/> (two where the range straddles a group) tests them all for less than the box
    /// tests that would separate them.
    /// </summary>
    public const int MergedLeafSlots = 4;

    /// <summary>The wide-tree leaf reference of binary node <paramref name="b"/> (a binary leaf or a merged subtree; &lt; 0), or 0 for an interior node.</summary>
    private static int LeafOf(ReadOnlySpan<BlasNode> binary, ReadOnlySpan<long> slots, int b)
    {
        ref readonly BlasNode n = ref binary[b];
        if (n.IsLeaf) return WideBvh.LeafRef(n.LeftOrFirst, n.Count);
        int first = (int)slots[b], end = (int)(slots[b] >> 32);
        return end - first <= MergedLeafSlots ? WideBvh.LeafRef(first, end - first) : 0;
    }

    /// <summary>
    /// The binary nodes that become the children of the wide node for binary node <paramref name="b"/>, with their
    /// <see cref="LeafOf"/> references (each computed once); returns how many.
    /// </summary>
    private static int Open(ReadOnlySpan<BlasNode> binary, ReadOnlySpan<long> slots, int b, Span<int> kids, Span<int> leaf)
    {
        int k;
        if (binary[b].IsLeaf) { kids[0] = b; leaf[0] = LeafOf(binary, slots, b); k = 1; } // a root leaf: one child
        else
        {
            kids[0] = binary[b].LeftOrFirst; kids[1] = kids[0] + 1; k = 2;
            leaf[0] = LeafOf(binary, slots, kids[0]); leaf[1] = LeafOf(binary, slots, kids[1]);
        }
        while (k < WideBvh.Width)
        {
            int open = -1;
            float largest = float.NegativeInfinity;
            for (int i = 0; i < k; i++)
            {
                if (leaf[i] != 0) continue;
                float area = HalfArea(binary[kids[i]]);
                if (area > largest) { largest = area; open = i; }
            }
            if (open < 0) break;
            int left = binary[kids[open]].LeftOrFirst;
            kids[open] = left; leaf[open] = LeafOf(binary, slots, left);
            kids[k] = left + 1; leaf[k++] = LeafOf(binary, slots, left + 1);
        }
        return k;
    }

    /// <summary>Wide nodes in the subtree of binary node <paramref name="b"/> (the same walk as <see cref="Emit"/>).</summary>
    [SkipLocalsInit]
    private static int Count(ReadOnlySpan<BlasNode> binary, ReadOnlySpan<long> slots, int b)
    {
        Span<int> kids = stackalloc int[WideBvh.Width], leaf = stackalloc int[WideBvh.Width];
        int k = Open(binary, slots, b, kids, leaf), nodes = 1;
        for (int i = 0; i < k; i++)
            if (leaf[i] == 0) nodes += Count(binary, slots, kids[i]);
        return nodes;
    }

    /// <summary>Emits the wide node for binary node <paramref name="b"/> and, depth first, its subtrees; returns its index.</summary>
    [SkipLocalsInit]
    private int Emit(ReadOnlySpan<BlasNode> binary, ReadOnlySpan<long> slots, int b)
    {
        Span<int> kids = stackalloc int[WideBvh.Width], leaf = stackalloc int[WideBvh.Width];
        int k = Open(binary, slots, b, kids, leaf);
        int me = _count++;
        const int W = WideBvh.Width;
        ref float node = ref _out[_base + WideBvh.NodeFloats * me];
        for (int i = 0; i < W; i++)
        {
            if (i < k)
            {
                ref readonly BlasNode n = ref binary[kids[i]];
                Unsafe.Add(ref node, i) = n.MinX; Unsafe.Add(ref node, W + i) = n.MinY; Unsafe.Add(ref node, 2 * W + i) = n.MinZ;
                Unsafe.Add(ref node, 3 * W + i) = n.MaxX; Unsafe.Add(ref node, 4 * W + i) = n.MaxY; Unsafe.Add(ref node, 5 * W + i) = n.MaxZ;
            }
            else
            {
                Unsafe.Add(ref node, i) = Unsafe.Add(ref node, W + i) = Unsafe.Add(ref node, 2 * W + i) = float.PositiveInfinity;
                Unsafe.Add(ref node, 3 * W + i) = Unsafe.Add(ref node, 4 * W + i) = Unsafe.Add(ref node, 5 * W + i) = float.NegativeInfinity;
            }
        }
        ref int child = ref Unsafe.As<float, int>(ref Unsafe.Add(ref node, WideBvh.ChildRow)); // bits, not float values
        for (int i = WideBvh.ChildRow; i < WideBvh.NodeFloats; i++) Unsafe.Add(ref node, i) = 0; // empty lanes' references and the padding
        for (int i = 0; i < k; i++)
            Unsafe.Add(ref child, i) = leaf[i] != 0 ? leaf[i] : Emit(binary, slots, kids[i]);
        return me;
    }
}
