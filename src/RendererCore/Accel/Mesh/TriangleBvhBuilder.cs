using System;
using System.Buffers;
using System.Collections.Generic;
using System.Runtime.CompilerServices;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Runtime.Intrinsics.X86;
using System.Threading.Tasks;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Binned-SAH top-down builder for <see cref="TriangleBvh"/>, in float on the exact float triangle boxes.
/// </summary>
/// <remarks>
/// <para><b>Memory traffic.</b> The builder partitions 32-byte primitive references (box with the triangle
/// index in the spare lane) in place, so every pass over a node reads one contiguous range. The bins also
/// collect the centroid bounds, so a child's box and centroid box are known from its parent's binning and
/// no extra pass over the items is needed per node. Scratch arrays come from <see cref="ArrayPool{T}"/>; a
/// build allocates only its results and, above the parallel threshold, a few task closures.</para>
/// <para><b>Determinism.</b> Every decision at a node depends only on the items of that node, and the items
/// of a node occupy a fixed range of the reference array and a fixed range of temporary node slots (a node
/// with n items owns 2n − 1 slots: itself, then its left subtree's, then its right subtree's). Subtrees
/// therefore build independently — on any thread, in any order — into the same places, and a final
/// depth-first pass packs siblings next to each other. The result is bit-identical for any degree of
/// parallelism.</para>
/// <para><b>Depth.</b> As in <see cref="AabbBvhBuilder"/>, a SAH split too lopsided to finish within
/// <see cref="TriangleBvh.MaxDepth"/> is replaced by an object-median split, which halves the node.</para>
/// </remarks>
[SkipLocalsInit] // the stackalloc'd bins of every node are initialised where used; zeroing them cost ~4 % of a build
internal sealed class TriangleBvhBuilder
{
    private const int MaxBins = 16;
    private const int TwoBinSetsFrom = 64; // items; below, clearing and merging a second set costs more than it saves
    private const float TraversalCost = 1f; // one box-pair test, relative to one triangle test
    private const float NoSplit = float.PositiveInfinity;

    /// <summary>Exact float box of one triangle; lane 3 of <see cref="Min"/> holds its index (int bits), of <see cref="Max"/> 0.</summary>
    private struct PrimRef
    {
        public Vector128<float> Min, Max;
    }

    /// <summary>Box of a set of items and box of their doubled centroids (min + max).</summary>
    private struct Range
    {
        public Vector128<float> Min, Max, CMin, CMax;
    }

    private struct Bin
    {
        public Vector128<float> Min, Max;
        public int Count;
    }

    private readonly PrimRef[] _refs;  // rented; the first _n are live
    private readonly BlasNode[] _temp; // rented; interior: LeftOrFirst = right child's slot (left is slot + 1)
    private readonly int _n;
    private readonly ParallelOptions _parallel;
    private readonly int _parallelThreshold;

    // x86 minps/maxps. Vector128.Min/Max follow IEEE 754-2019 minimum/maximum (NaN and signed-zero rules) and
    // cost three instructions each on .NET 9+; every input here is finite, where both agree up to the sign of 0.
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector128<float> Min(Vector128<float> a, Vector128<float> b) => Sse.IsSupported ? Sse.Min(a, b) : Vector128.Min(a, b);

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector128<float> Max(Vector128<float> a, Vector128<float> b) => Sse.IsSupported ? Sse.Max(a, b) : Vector128.Max(a, b);

    private static Vector128<float> Keep => Vector128.Create(-1, -1, -1, 0).AsSingle();
    private static Range EmptyRange => new()
    {
        Min = Vector128.Create(float.PositiveInfinity), Max = Vector128.Create(float.NegativeInfinity),
        CMin = Vector128.Create(float.PositiveInfinity), CMax = Vector128.Create(float.NegativeInfinity),
    };

    private TriangleBvhBuilder(int n, TriangleBvhBuildOptions options)
    {
        _n = n;
        _refs = ArrayPool<PrimRef>.Shared.Rent(n);
        _temp = ArrayPool<BlasNode>.Shared.Rent(2 * n - 1);
        LargeArrays.Advise(_refs); // fresh on a process's first build: fault them in 2 MiB at a time
        LargeArrays.Advise(_temp);
        _parallel = new ParallelOptions { MaxDegreeOfParallelism = options.MaxDegreeOfParallelism };
        _parallelThreshold = Math.Max(2, options.ParallelThreshold);
    }

    /// <summary>
    /// Builds over the given (valid) triangles of a mesh. Returns packed nodes, the mesh triangle of every leaf
    /// slot, and the depth.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveOptimization)] // called once per build, loops over every triangle
    public static (BlasNode[] Nodes, int[] SlotTriangles, int Depth) Build(
        ReadOnlySpan<float> positions, ReadOnlySpan<int> indices, ReadOnlySpan<int> triangles, TriangleBvhBuildOptions options)
    {
        int n = triangles.Length;
        if (n == 0) return (Array.Empty<BlasNode>(), Array.Empty<int>(), 0);
        var b = new TriangleBvhBuilder(n, options);
        try
        {
            Range root = b.Load(positions, indices, triangles);
            (int depth, int nodes) = b.BuildNode(0, 0, n, 0, root);
            int[] slotTriangles = GC.AllocateUninitializedArray<int>(n);
            for (int s = 0; s < n; s++) slotTriangles[s] = IdOf(b._refs[s]);
            return (b.Pack(nodes), slotTriangles, depth);
        }
        finally
        {
            ArrayPool<PrimRef>.Shared.Return(b._refs);
            ArrayPool<BlasNode>.Shared.Return(b._temp);
        }
    }

    private static int IdOf(in PrimRef r) => r.Min.AsInt32().GetElement(3);

    // Called once per build: optimise at once rather than run a long loop in unoptimised tier-0 code.
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private Range Load(ReadOnlySpan<float> positions, ReadOnlySpan<int> indices, ReadOnlySpan<int> triangles)
    {
        Range r = EmptyRange;
        for (int k = 0; k < triangles.Length; k++)
        {
            int t = triangles[k];
            int v0 = 3 * indices[3 * t], v1 = 3 * indices[3 * t + 1], v2 = 3 * indices[3 * t + 2];
            var p0 = Vector128.Create(positions[v0], positions[v0 + 1], positions[v0 + 2], 0);
            var p1 = Vector128.Create(positions[v1], positions[v1 + 1], positions[v1 + 2], 0);
            var p2 = Vector128.Create(positions[v2], positions[v2 + 1], positions[v2 + 2], 0);
            Vector128<float> min = Min(p0, Min(p1, p2));
            Vector128<float> max = Max(p0, Max(p1, p2));
            _refs[k] = new PrimRef { Min = min.WithElement(3, BitConverter.Int32BitsToSingle(t)), Max = max };
            Include(ref r, min, max);
        }
        return r;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void Include(ref Range r, Vector128<float> min, Vector128<float> max)
    {
        Vector128<float> c = (min & Keep) + max;
        r.Min = Min(r.Min, min);
        r.Max = Max(r.Max, max);
        r.CMin = Min(r.CMin, c);
        r.CMax = Max(r.CMax, c);
    }

    private (int Depth, int Nodes) BuildNode(int slot, int start, int count, int depth, Range range)
    {
        int leftCount = ChooseSplit(start, count, depth, range, out Range left, out Range right);
        if (leftCount == 0)
        {
            _temp[slot] = NodeOf(range, start, count);
            return (depth, 1);
        }

        int leftSlot = slot + 1, rightSlot = slot + 2 * leftCount, rightCount = count - leftCount;
        _temp[slot] = NodeOf(range, rightSlot, 0);
        (int Depth, int Nodes) l, r;
        if (count >= _parallelThreshold && _parallel.MaxDegreeOfParallelism != 1)
            (l, r) = BuildChildrenInParallel(slot, start, count, leftCount, depth, left, right);
        else
        {
            l = BuildNode(leftSlot, start, leftCount, depth + 1, left);
            r = BuildNode(rightSlot, start + leftCount, rightCount, depth + 1, right);
        }
        return (Math.Max(l.Depth, r.Depth), 1 + l.Nodes + r.Nodes);
    }

    /// <summary>
    /// Both subtrees as parallel tasks. A separate method, so that the closure is allocated only here and not on
    /// every (sequential) call of <see cref="BuildNode"/>, whose captured locals it would otherwise hoist.
    /// </summary>
    private ((int Depth, int Nodes) Left, (int Depth, int Nodes) Right) BuildChildrenInParallel(
        int slot, int start, int count, int leftCount, int depth, Range left, Range right)
    {
        (int, int) dl = default, dr = default;
        Parallel.Invoke(_parallel,
            () => dl = BuildNode(slot + 1, start, leftCount, depth + 1, left),
            () => dr = BuildNode(slot + 2 * leftCount, start + leftCount, count - leftCount, depth + 1, right));
        return (dl, dr);
    }

    private static BlasNode NodeOf(in Range r, int leftOrFirst, int count) =>
        new(r.Min.GetElement(0), r.Min.GetElement(1), r.Min.GetElement(2),
            r.Max.GetElement(0), r.Max.GetElement(1), r.Max.GetElement(2), leftOrFirst, count);

    private static float HalfArea(Vector128<float> min, Vector128<float> max)
    {
        Vector128<float> e = max - min;
        float ex = e.GetElement(0), ey = e.GetElement(1), ez = e.GetElement(2);
        return ex < 0 ? 0 : ex * ey + ey * ez + ez * ex;
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static void AddToBins(ref Bin set, in PrimRef p, Vector128<float> lo, Vector128<float> scale, Vector128<int> last)
    {
        Vector128<float> min = p.Min, max = p.Max;
        Vector128<int> b = BinsOf((min & Keep) + max, lo, scale, last);
        ref Bin bx = ref Unsafe.Add(ref set, b.GetElement(0));
        bx.Min = Min(bx.Min, min); bx.Max = Max(bx.Max, max); bx.Count++;
        ref Bin by = ref Unsafe.Add(ref set, MaxBins + b.GetElement(1));
        by.Min = Min(by.Min, min); by.Max = Max(by.Max, max); by.Count++;
        ref Bin bz = ref Unsafe.Add(ref set, 2 * MaxBins + b.GetElement(2));
        bz.Min = Min(bz.Min, min); bz.Max = Max(bz.Max, max); bz.Count++;
    }

    /// <summary>Partitions the node's items and returns the left count (children's ranges out), or 0 to make a leaf.</summary>
    private int ChooseSplit(int start, int count, int depth, in Range range, out Range left, out Range right)
    {
        left = right = default;
        if (count <= TriangleBvh.MinLeafSize) return 0;

        float nodeArea = HalfArea(range.Min, range.Max);
        Span<Bin> bins = stackalloc Bin[2 * 3 * MaxBins]; // two sets: see BestBinnedSplit
        int binCount = BinCount(count);
        (float cost, int axis, int plane, Vector128<float> lo, Vector128<float> scale) =
            BestBinnedSplit(start, count, range, bins, binCount);
        bool sahSplitExists = axis >= 0;
        if (count <= TriangleBvh.MaxLeafSize)
        {
            float splitCost = sahSplitExists && nodeArea > 0 ? TraversalCost + cost / nodeArea : NoSplit;
            if (count <= splitCost) return 0;
        }

        int leftCount = 0;
        if (sahSplitExists)
        {
            leftCount = Partition(start, count, axis, plane, lo, scale, out left, out right);
            for (int b = 0; b < binCount; b++)
            {
                ref Bin bin = ref bins[axis * MaxBins + b];
                ref Range side = ref b < plane ? ref left : ref right;
                side.Min = Min(side.Min, bin.Min);
                side.Max = Max(side.Max, bin.Max);
            }
        }
        int larger = Math.Max(leftCount, count - leftCount);
        if (leftCount == 0 || depth + 1 + LevelsToLeaf(larger) > TriangleBvh.MaxDepth)
        {
            leftCount = MedianSplit(start, count, range);
            left = RangeOf(start, leftCount);
            right = RangeOf(start + leftCount, count - leftCount);
        }
        return leftCount;
    }

    /// <summary>
    /// Bins per axis: few for small nodes, where the fixed cost of clearing and sweeping bins would dominate and
    /// a coarse plane loses little (the rule Embree uses, 4 + n/20, capped at <see cref="MaxBins"/>).
    /// </summary>
    private static int BinCount(int count) => Math.Min(MaxBins, 4 + count / 20);

    /// <summary>Halvings needed before <paramref name="count"/> items fit one leaf (see <see cref="AabbBvhBuilder.LevelsToLeaf"/>).</summary>
    internal static int LevelsToLeaf(int count)
    {
        int levels = 0;
        while (count > TriangleBvh.MaxLeafSize) { count = (count + 1) / 2; levels++; }
        return levels;
    }

    /// <summary>Bin of each axis for a doubled centroid; the same expression serves binning and partitioning.</summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static Vector128<int> BinsOf(Vector128<float> c, Vector128<float> lo, Vector128<float> scale, Vector128<int> last)
    {
        // Truncation toward zero; arguments are ≥ 0 up to rounding, and clamped anyway.
        Vector128<float> x = (c - lo) * scale;
        Vector128<int> b = Sse2.IsSupported ? Sse2.ConvertToVector128Int32WithTruncation(x) : Vector128.ConvertToInt32(x);
        return Vector128.Min(Vector128.Max(b, Vector128<int>.Zero), last);
    }

    /// <summary>Lowest-cost (Σ count·half-area) plane over the three axes; ties go to the lower axis, then plane.</summary>
    private (float Cost, int Axis, int Plane, Vector128<float> Lo, Vector128<float> Scale) BestBinnedSplit(
        int start, int count, in Range range, Span<Bin> bins, int binCount)
    {
        Vector128<float> extent = range.CMax - range.CMin;
        Vector128<float> scale = Vector128.Create(binCount * 0.99999f) / extent;
        // Axes with no centroid extent (or a non-finite scale) do not split; their lanes bin everything to 0.
        Vector128<float> usable = Vector128.GreaterThan(extent, Vector128<float>.Zero) &
                                  Vector128.LessThan(Vector128.Abs(scale), Vector128.Create(float.PositiveInfinity)) & Keep;
        scale &= usable;
        Vector128<float> lo = range.CMin & Keep;
        if (usable == Vector128<float>.Zero) return (NoSplit, -1, -1, lo, scale);

        var empty = new Bin { Min = Vector128.Create(float.PositiveInfinity), Max = Vector128.Create(float.NegativeInfinity) };
        for (int a = 0; a < 3; a++) // only the bins in use: most nodes are small and use 4–5 of the 16
            for (int b = 0; b < binCount; b++) bins[a * MaxBins + b] = empty;
        ref Bin set = ref MemoryMarshal.GetReference(bins);
        ref PrimRef p = ref Unsafe.Add(ref MemoryMarshal.GetArrayDataReference(_refs), start);
        var last = Vector128.Create(binCount - 1);
        if (count < TwoBinSetsFrom)
            for (int k = 0; k < count; k++) AddToBins(ref set, Unsafe.Add(ref p, k), lo, scale, last);
        else
        {
            // Neighbouring items mostly fall into the same bins, so each update waits for the previous one's store;
            // alternating two sets of bins halves that chain. Min, max and counts are exact, so merging the sets
            // gives the same bins as one set (up to which of +0 and −0 a bound keeps where a bin holds both: minps
            // returns its second operand on equal inputs, and no comparison of the slab tests tells them apart).
            ref Bin odd = ref Unsafe.Add(ref set, 3 * MaxBins);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < binCount; b++) Unsafe.Add(ref odd, a * MaxBins + b) = empty;
            int k = 0;
            for (; k + 1 < count; k += 2)
            {
                AddToBins(ref set, Unsafe.Add(ref p, k), lo, scale, last);
                AddToBins(ref odd, Unsafe.Add(ref p, k + 1), lo, scale, last);
            }
            if (k < count) AddToBins(ref set, Unsafe.Add(ref p, k), lo, scale, last);
            for (int a = 0; a < 3; a++)
                for (int b = 0; b < binCount; b++)
                {
                    ref Bin x = ref bins[a * MaxBins + b];
                    ref Bin y = ref Unsafe.Add(ref odd, a * MaxBins + b);
                    x.Min = Min(x.Min, y.Min); x.Max = Max(x.Max, y.Max); x.Count += y.Count;
                }
        }

        float bestCost = NoSplit;
        int bestAxis = -1, bestPlane = -1;
        Span<float> rightArea = stackalloc float[MaxBins];
        for (int a = 0; a < 3; a++)
        {
            if (usable.GetElement(a) == 0) continue;
            Vector128<float> accMin = empty.Min, accMax = empty.Max;
            for (int b = binCount - 1; b > 0; b--)
            {
                accMin = Min(accMin, bins[a * MaxBins + b].Min);
                accMax = Max(accMax, bins[a * MaxBins + b].Max);
                rightArea[b] = HalfArea(accMin, accMax);
            }
            accMin = empty.Min; accMax = empty.Max;
            int leftN = 0;
            for (int plane = 1; plane < binCount; plane++)
            {
                ref Bin bin = ref bins[a * MaxBins + plane - 1];
                accMin = Min(accMin, bin.Min);
                accMax = Max(accMax, bin.Max);
                leftN += bin.Count;
                int rightN = count - leftN;
                if (leftN == 0 || rightN == 0) continue;
                float cost = leftN * HalfArea(accMin, accMax) + rightN * rightArea[plane];
                if (cost < bestCost) { bestCost = cost; bestAxis = a; bestPlane = plane; }
            }
        }
        return (bestCost, bestAxis, bestPlane, lo, scale);
    }

    /// <summary>
    /// In-place partition: references whose bin is below <paramref name="plane"/> first, which also yields the
    /// children's centroid boxes; their geometric boxes come from the bins. Deterministic.
    /// </summary>
    private int Partition(int start, int count, int axis, int plane, Vector128<float> lo, Vector128<float> scale,
        out Range left, out Range right)
    {
        left = right = EmptyRange;
        ref PrimRef refs = ref MemoryMarshal.GetArrayDataReference(_refs);
        Vector128<float> keep = Keep;
        var last = Vector128.Create(int.MaxValue); // the clamp to the top bin cannot move a bin across plane
        int i = start, j = start + count - 1;
        while (true)
        {
            // Scan from the front for a right item and from the back for a left one; swap them. Each item is
            // classified once, and its centroid goes to the side it ends on.
            Vector128<float> ci = default, cj = default;
            bool misplacedFront = false, misplacedBack = false;
            for (; i <= j; i++)
            {
                ref PrimRef p = ref Unsafe.Add(ref refs, i);
                ci = (p.Min & keep) + p.Max;
                if (BinsOf(ci, lo, scale, last).GetElement(axis) >= plane) { misplacedFront = true; break; }
                left.CMin = Min(left.CMin, ci); left.CMax = Max(left.CMax, ci);
            }
            if (!misplacedFront) break;
            for (; j > i; j--)
            {
                ref PrimRef p = ref Unsafe.Add(ref refs, j);
                cj = (p.Min & keep) + p.Max;
                if (BinsOf(cj, lo, scale, last).GetElement(axis) < plane) { misplacedBack = true; break; }
                right.CMin = Min(right.CMin, cj); right.CMax = Max(right.CMax, cj);
            }
            right.CMin = Min(right.CMin, ci); right.CMax = Max(right.CMax, ci);
            if (!misplacedBack) break; // j == i: item i and all after it are right
            left.CMin = Min(left.CMin, cj); left.CMax = Max(left.CMax, cj);
            ref PrimRef pi = ref Unsafe.Add(ref refs, i), pj = ref Unsafe.Add(ref refs, j);
            (pi, pj) = (pj, pi);
            i++;
            j--;
        }
        return i - start;
    }

    private Range RangeOf(int start, int count)
    {
        Range r = EmptyRange;
        for (int k = start; k < start + count; k++) Include(ref r, _refs[k].Min, _refs[k].Max);
        return r;
    }

    /// <summary>Object-median split along the widest centroid axis, ordered by (centroid, triangle) — a total order.</summary>
    private int MedianSplit(int start, int count, in Range range)
    {
        Vector128<float> e = range.CMax - range.CMin;
        float ex = e.GetElement(0), ey = e.GetElement(1), ez = e.GetElement(2);
        int axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
        if (!(Math.Max(ex, Math.Max(ey, ez)) > 0)) axis = -1;
        _refs.AsSpan(start, count).Sort(new CentroidOrder(axis));
        return count / 2;
    }

    private readonly struct CentroidOrder : IComparer<PrimRef>
    {
        private readonly int _axis;

        public CentroidOrder(int axis) { _axis = axis; }

        public int Compare(PrimRef x, PrimRef y)
        {
            if (_axis >= 0)
            {
                float cx = x.Min.GetElement(_axis) + x.Max.GetElement(_axis);
                float cy = y.Min.GetElement(_axis) + y.Max.GetElement(_axis);
                int c = cx.CompareTo(cy);
                if (c != 0) return c;
            }
            return IdOf(x).CompareTo(IdOf(y));
        }
    }

    /// <summary>Depth-first renumbering into an exact-size array, siblings adjacent, root at 0.</summary>
    // Called once per build: optimise at once rather than run a long loop in unoptimised tier-0 code.
    [MethodImpl(MethodImplOptions.AggressiveOptimization)]
    private BlasNode[] Pack(int nodeCount)
    {
        BlasNode[] output = LargeArrays.Allocate<BlasNode>(nodeCount); // the walk writes every slot
        // Each interior node pops one entry and pushes two, so the stack never exceeds MaxDepth + 2.
        Span<int> pendingTemp = stackalloc int[TriangleBvh.MaxDepth + 2];
        Span<int> pendingOut = stackalloc int[TriangleBvh.MaxDepth + 2];
        int sp = 0, next = 1;
        pendingTemp[sp] = 0; pendingOut[sp++] = 0;
        while (sp > 0)
        {
            --sp;
            int t = pendingTemp[sp], o = pendingOut[sp];
            BlasNode n = _temp[t];
            if (n.Count > 0) { output[o] = n; continue; }
            int children = next;
            next += 2;
            output[o] = new BlasNode(n.MinX, n.MinY, n.MinZ, n.MaxX, n.MaxY, n.MaxZ, children, 0);
            pendingTemp[sp] = n.LeftOrFirst; pendingOut[sp++] = children + 1; // right
            pendingTemp[sp] = t + 1; pendingOut[sp++] = children;            // left, popped first
        }
        return output;
    }
}
