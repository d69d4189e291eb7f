using System;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics.X86;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// An eight-wide BVH collapsed from a <see cref="TriangleBvh"/>'s binary tree (<see cref="WideBvhCollapse"/>), with
/// the straight-segment queries that <see cref="TriangleBvh.ClosestHit"/> and <see cref="TriangleBvh.AnyHit"/> run on.
/// </summary>
/// <remarks>
/// <para><b>Layout.</b> A node is 64 floats (256 bytes, four cache lines, 64-byte aligned): six rows of eight
/// floats — min x, min y, min z, max x, max y, max z of its children, struct-of-arrays so one 256-bit load feeds
/// one plane of all eight — then eight child references. A reference ≥ 0 is a node index; a leaf is
/// ~(first slot · 8 + count − 1), so leaves (≤ <see cref="TriangleBvh.MaxLeafSize"/> triangles) cost no node of
/// their own. The child boxes are exactly the binary nodes' float boxes; leaf slots and triangle corners are the
/// binary tree's, and the corners are the BLAS's own <see cref="WatertightBatch"/> groups.</para>
/// <para><b>Exactness.</b> <see cref="WideSlabTest"/> passes a box iff the binary tree's <see cref="SlabTest"/>
/// does; culling by the best t so far keeps boxes with entry t ≤ best; and the closest hit is the minimum of
/// (t, triangle) over the triangles the watertight test accepts, whatever the visiting order. Results are
/// therefore bit-identical to the binary traversal and to brute force.</para>
/// <para><b>Traversal.</b> All hit children are pushed with their entry t, sorted so the nearest is taken next;
/// the others are skipped on pop once a closer hit is known.</para>
/// </remarks>
internal sealed class WideBvh
{
    /// <summary>Children per node.</summary>
    public const int Width = 8;
    /// <summary>Floats per node: six plane rows of <see cref="Width"/>, <see cref="Width"/> child references, padding to 256 bytes.</summary>
    public const int NodeFloats = 64;
    /// <summary>Float offset of the child references in a node.</summary>
    public const int ChildRow = 6 * Width;
    /// <summary>Leaf slots must fit the reference encoding (first · 8 + count − 1 in 31 bits).</summary>
    public const int MaxSlots = 1 << 28;
    // Each node visited pops one entry and pushes at most Width, and the wide tree is no deeper than the binary one.
    private const int StackSize = (Width - 1) * TriangleBvh.MaxDepth + Width;

    private readonly float[] _nodes;   // pinned; node i starts at _base + NodeFloats · i
    private readonly int _base;
    private readonly float[] _groups;  // the TriangleBvh's leaf-slot corners, WatertightBatch groups of four slots
    private readonly int[] _slotTriangle;
    private readonly double _scale;

    public WideBvh(float[] nodes, int baseOffset, int nodeCount, float[] groups, int[] slotTriangle, double scale)
    {
        _nodes = nodes;
        _base = baseOffset;
        NodeCount = nodeCount;
        _groups = groups;
        _slotTriangle = slotTriangle;
        _scale = scale;
    }

    /// <summary>Nodes in the tree (root at 0).</summary>
    public int NodeCount { get; }

    /// <summary>Bytes of node storage in use.</summary>
    public long NodeBytes => 4L * NodeFloats * NodeCount;

    /// <summary>
    /// Whether a segment gives NaN-free slab tests: x86 max/min drop a NaN operand, so a NaN t would let the empty
    /// lanes ([+∞, −∞] boxes) pass. A segment with a NaN or infinite coordinate or extent hits nothing (the binary
    /// tree culls it at the root, and the watertight test rejects it).
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static bool IsFinite(Double3 a, Double3 b)
    {
        Double3 d = b - a;
        return double.IsFinite(a.X) && double.IsFinite(a.Y) && double.IsFinite(a.Z) && double.IsFinite(d.X) && double.IsFinite(d.Y) && double.IsFinite(d.Z);
    }

    /// <summary>The lanes of group <paramref name="g"/> inside the slot range [first, end).</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static uint LanesOf(int g, int first, int end)
    {
        int lo = Math.Max(first - 4 * g, 0), hi = Math.Min(end - 4 * g, 4);
        return (0xFu >> (4 - hi)) & (0xFu << lo);
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    internal static int LeafRef(int first, int count) => ~(first * 8 + count - 1);

    /// <summary>The same answer as <see cref="TriangleBvh.ClosestHit"/>: smallest t, ties to the lowest triangle.</summary>
    [SkipLocalsInit]
    public bool ClosestHit(Double3 a, Double3 b, out MeshHit hit)
    {
        hit = default;
        if (!IsFinite(a, b)) return false;
        var slab = new WideSlabTest(a, b, _scale);
        var seg = new WatertightSegment(a, b);
        ref float nodes = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_nodes), _base);
        ref float groups = ref MemoryMarshal.GetArrayDataReference(_groups);
        Span<double> tuv = stackalloc double[12];
        ref double t4 = ref MemoryMarshal.GetReference(tuv);
        ref double u4 = ref Unsafe.Add(ref t4, 4), v4 = ref Unsafe.Add(ref t4, 8);
        Span<int> stackRef = stackalloc int[StackSize];
        Span<double> stackT = stackalloc double[StackSize];
        Span<double> tNear = stackalloc double[Width];
        ref double tn = ref MemoryMarshal.GetReference(tNear);
        ref int sRef = ref MemoryMarshal.GetReference(stackRef);
        ref double sT = ref MemoryMarshal.GetReference(stackT);
        int sp = 0, current = 0;
        double best = 1.0, bu = 0, bv = 0;
        int bestTri = -1, bestSlot = -1;
        while (true)
        {
            if (current >= 0)
            {
                ref float node = ref Unsafe.Add(ref nodes, NodeFloats * current);
                uint mask = slab.Hit8(ref node, best, ref tn);
                if (mask != 0)
                {
                    ref int child = ref Unsafe.As<float, int>(ref Unsafe.Add(ref node, ChildRow));
                    int lane = System.Numerics.BitOperations.TrailingZeroCount(mask);
                    mask &= mask - 1;
                    if (mask == 0) { current = Unsafe.Add(ref child, lane); continue; }
                    // Two or more: insert all into the stack top in descending entry t, then take the nearest.
                    // (Unchecked refs: sp + Width ≤ StackSize holds by the depth bound.)
                    int bottom = sp;
                    Unsafe.Add(ref sRef, sp) = Unsafe.Add(ref child, lane);
                    Unsafe.Add(ref sT, sp++) = Unsafe.Add(ref tn, lane);
                    do
                    {
                        lane = System.Numerics.BitOperations.TrailingZeroCount(mask);
                        mask &= mask - 1;
                        double t = Unsafe.Add(ref tn, lane);
                        int j = sp++;
                        while (j > bottom && Unsafe.Add(ref sT, j - 1) < t)
                        {
                            Unsafe.Add(ref sT, j) = Unsafe.Add(ref sT, j - 1);
                            Unsafe.Add(ref sRef, j) = Unsafe.Add(ref sRef, j - 1);
                            j--;
                        }
                        Unsafe.Add(ref sT, j) = t;
                        Unsafe.Add(ref sRef, j) = Unsafe.Add(ref child, lane);
                    } while (mask != 0);
                    current = Unsafe.Add(ref sRef, --sp);
                    continue;
                }
            }
            else
            {
                int code = ~current, first = code >> 3, end = first + (code & 7) + 1;
                if (Avx.IsSupported)
                {
                    for (int g = first >> 2; 4 * g < end; g++)
                    {
                        uint accepted = WatertightBatch.Intersect4(seg, ref Unsafe.Add(ref groups, WatertightBatch.GroupFloats * g), LanesOf(g, first, end), best, ref t4, ref u4, ref v4);
                        while (accepted != 0)
                        {
                            int lane = System.Numerics.BitOperations.TrailingZeroCount(accepted);
                            accepted &= accepted - 1;
                            // All lanes were tested against the best t before this group: re-check against the current one.
                            double t = Unsafe.Add(ref t4, lane);
                            if (t > best) continue;
                            int tri = _slotTriangle[4 * g + lane];
                            if (t < best || bestTri < 0 || tri < bestTri) { best = t; bu = Unsafe.Add(ref u4, lane); bv = Unsafe.Add(ref v4, lane); bestTri = tri; bestSlot = 4 * g + lane; }
                        }
                    }
                }
                else
                {
                    for (int s = first; s < end; s++)
                    {
                        if (!seg.Intersect(ref Unsafe.Add(ref groups, WatertightBatch.IndexOf(s, 0)), 4, best, out double t, out double u, out double v)) continue;
                        int tri = _slotTriangle[s];
                        if (t < best || bestTri < 0 || tri < bestTri) { best = t; bu = u; bv = v; bestTri = tri; bestSlot = s; }
                    }
                }
            }
            while (true)
            {
                if (sp == 0)
                {
                    if (bestTri < 0) return false;
                    hit = new MeshHit(bestTri, best, bu, bv, bestSlot);
                    return true;
                }
                --sp;
                if (Unsafe.Add(ref sT, sp) <= best) { current = Unsafe.Add(ref sRef, sp); break; }
            }
        }
    }

    /// <summary>The same answer as <see cref="TriangleBvh.AnyHit"/>; stops at the first hit found.</summary>
    [SkipLocalsInit]
    public bool AnyHit(Double3 a, Double3 b)
    {
        if (!IsFinite(a, b)) return false;
        var slab = new WideSlabTest(a, b, _scale);
        var seg = new WatertightSegment(a, b);
        ref float nodes = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_nodes), _base);
        ref float groups = ref MemoryMarshal.GetArrayDataReference(_groups);
        Span<double> tuv = stackalloc double[12];
        ref double t4 = ref MemoryMarshal.GetReference(tuv);
        ref double u4 = ref Unsafe.Add(ref t4, 4), v4 = ref Unsafe.Add(ref t4, 8);
        Span<int> stack = stackalloc int[StackSize];
        Span<double> tNear = stackalloc double[Width];
        ref double tn = ref MemoryMarshal.GetReference(tNear);
        int sp = 0, current = 0;
        while (true)
        {
            if (current >= 0)
            {
                ref float node = ref Unsafe.Add(ref nodes, NodeFloats * current);
                uint mask = slab.Hit8(ref node, 1.0, ref tn);
                ref int child = ref Unsafe.As<float, int>(ref Unsafe.Add(ref node, ChildRow));
                while (mask != 0)
                {
                    stack[sp++] = Unsafe.Add(ref child, System.Numerics.BitOperations.TrailingZeroCount(mask));
                    mask &= mask - 1;
                }
            }
            else
            {
                int code = ~current, first = code >> 3, end = first + (code & 7) + 1;
                if (Avx.IsSupported)
                {
                    for (int g = first >> 2; 4 * g < end; g++)
                        if (WatertightBatch.Intersect4(seg, ref Unsafe.Add(ref groups, WatertightBatch.GroupFloats * g), LanesOf(g, first, end), 1.0, ref t4, ref u4, ref v4) != 0)
                            return true;
                }
                else
                {
                    for (int s = first; s < end; s++)
                        if (seg.Intersect(ref Unsafe.Add(ref groups, WatertightBatch.IndexOf(s, 0)), 4, 1.0, out _, out _, out _)) return true;
                }
            }
            if (sp == 0) return false;
            current = stack[--sp];
        }
    }
}
