using System;
using System.Collections.Generic;
using System.Runtime.InteropServices;
using System.Runtime.Intrinsics;
using System.Threading.Tasks;

namespace XPrimeRay.RendererCore.Accel.Mesh;

/// <summary>
/// Binned-SAH top-down builder for <see cref="TriangleBvh"/>, in float on the exact float triangle boxes.
/// </summary>
/// <remarks>
/// <para><b>Determinism.</b> Every decision at a node depends only on the items of that node, and the items
/// of a node occupy a fixed range of the item array and a fixed range of temporary node slots (a node with n
/// items owns 2n − 1 slots: itself, then its left subtree's, then its right subtree's). Subtrees therefore
/// build independently — on any thread, in any order — into the same places, and a final depth-first pass
/// packs siblings next to each other. The result is bit-identical for any degree of parallelism.</para>
/// <para><b>Depth.</b> As in <see cref="AabbBvhBuilder"/>, a SAH split too lopsided to finish within
/// <see cref="TriangleBvh.MaxDepth"/> is replaced by an object-median split, which halves the node.</para>
/// </remarks>
internal sealed class TriangleBvhBuilder
{
    private const int Bins = 16;
    private const float TraversalCost = 1f; // one box-pair test, relative to one triangle test
    private const float NoSplit = float.PositiveInfinity;

    private readonly float[] _boxes;     // 8 per item: min x, y, z, 0, max x, y, z, 0 (two SIMD lanes-of-4)
    private readonly float[] _centroids; // 4 per item: box centre x, y, z, 0
    private readonly int[] _items;
    private readonly TempNode[] _temp;
    private readonly ParallelOptions _parallel;
    private readonly int _parallelThreshold;

    private struct TempNode
    {
        public float MinX, MinY, MinZ, MaxX, MaxY, MaxZ;
        public int Left, Right, First, Count; // Count > 0: leaf over items [First, First + Count)
    }

    private TriangleBvhBuilder(float[] boxes, TriangleBvhBuildOptions options)
    {
        int n = boxes.Length / 6;
        _boxes = new float[8 * n];
        _centroids = new float[4 * n];
        for (int i = 0; i < n; i++)
            for (int a = 0; a < 3; a++)
            {
                _boxes[8 * i + a] = boxes[6 * i + a];
                _boxes[8 * i + 4 + a] = boxes[6 * i + 3 + a];
                _centroids[4 * i + a] = boxes[6 * i + a] * 0.5f + boxes[6 * i + 3 + a] * 0.5f;
            }
        _items = new int[n];
        for (int i = 0; i < n; i++) _items[i] = i;
        _temp = new TempNode[Math.Max(1, 2 * n - 1)];
        _parallel = new ParallelOptions { MaxDegreeOfParallelism = options.MaxDegreeOfParallelism };
        _parallelThreshold = Math.Max(2, options.ParallelThreshold);
    }

    /// <summary>
    /// Builds over item boxes (6 floats each). Returns packed nodes, the item of every leaf slot and the depth.
    /// </summary>
    public static (BlasNode[] Nodes, int[] SlotItems, int Depth) Build(float[] boxes, TriangleBvhBuildOptions options)
    {
        if (boxes.Length == 0) return (Array.Empty<BlasNode>(), Array.Empty<int>(), 0);
        var b = new TriangleBvhBuilder(boxes, options);
        int depth = b.BuildNode(0, 0, b._items.Length, 0);
        return (b.Pack(), b._items, depth);
    }

    private int BuildNode(int slot, int start, int count, int depth)
    {
        ref TempNode node = ref _temp[slot];
        Span<float> cb = stackalloc float[6];
        Bounds(start, count, ref node, cb);

        int leftCount = ChooseSplit(start, count, depth, ref node, cb);
        if (leftCount == 0)
        {
            node.First = start;
            node.Count = count;
            return depth;
        }

        int left = slot + 1, right = slot + 2 * leftCount;
        node.Left = left;
        node.Right = right;
        node.Count = 0;
        int rightCount = count - leftCount;
        if (count >= _parallelThreshold && _parallel.MaxDegreeOfParallelism != 1)
        {
            int dl = 0, dr = 0;
            Parallel.Invoke(_parallel,
                () => dl = BuildNode(left, start, leftCount, depth + 1),
                () => dr = BuildNode(right, start + leftCount, rightCount, depth + 1));
            return Math.Max(dl, dr);
        }
        int d0 = BuildNode(left, start, leftCount, depth + 1);
        int d1 = BuildNode(right, start + leftCount, rightCount, depth + 1);
        return Math.Max(d0, d1);
    }

    /// <summary>Node box into <paramref name="node"/>, centroid box into <paramref name="cb"/>.</summary>
    private void Bounds(int start, int count, ref TempNode node, Span<float> cb)
    {
        Vector128<float> inf = Vector128.Create(float.PositiveInfinity), ninf = Vector128.Create(float.NegativeInfinity);
        Vector128<float> bmin = inf, bmax = ninf, cmin = inf, cmax = ninf;
        ref float boxes = ref MemoryMarshal.GetArrayDataReference(_boxes);
        ref float cents = ref MemoryMarshal.GetArrayDataReference(_centroids);
        for (int k = start; k < start + count; k++)
        {
            int i = _items[k];
            bmin = Vector128.Min(bmin, Vector128.LoadUnsafe(ref boxes, (nuint)(8 * i)));
            bmax = Vector128.Max(bmax, Vector128.LoadUnsafe(ref boxes, (nuint)(8 * i + 4)));
            Vector128<float> c = Vector128.LoadUnsafe(ref cents, (nuint)(4 * i));
            cmin = Vector128.Min(cmin, c);
            cmax = Vector128.Max(cmax, c);
        }
        node.MinX = bmin.GetElement(0); node.MinY = bmin.GetElement(1); node.MinZ = bmin.GetElement(2);
        node.MaxX = bmax.GetElement(0); node.MaxY = bmax.GetElement(1); node.MaxZ = bmax.GetElement(2);
        for (int a = 0; a < 3; a++) { cb[a] = cmin.GetElement(a); cb[3 + a] = cmax.GetElement(a); }
    }

    private static float HalfArea(float ex, float ey, float ez) => ex * ey + ey * ez + ez * ex;

    /// <summary>Partitions the node's items and returns the left count, or 0 to make a leaf.</summary>
    private int ChooseSplit(int start, int count, int depth, ref TempNode node, Span<float> cb)
    {
        if (count <= TriangleBvh.MinLeafSize) return 0;

        float nodeArea = HalfArea(node.MaxX - node.MinX, node.MaxY - node.MinY, node.MaxZ - node.MinZ);
        (float cost, int axis, int plane) = BestBinnedSplit(start, count, cb);
        bool sahSplitExists = axis >= 0;
        if (count <= TriangleBvh.MaxLeafSize)
        {
            float splitCost = sahSplitExists && nodeArea > 0 ? TraversalCost + cost / nodeArea : NoSplit;
            if (count <= splitCost) return 0;
        }

        int leftCount = sahSplitExists ? Partition(start, count, axis, plane, cb) : 0;
        int larger = Math.Max(leftCount, count - leftCount);
        if (leftCount == 0 || depth + 1 + LevelsToLeaf(larger) > TriangleBvh.MaxDepth)
            leftCount = MedianSplit(start, count, cb);
        return leftCount;
    }

    /// <summary>Halvings needed before <paramref name="count"/> items fit one leaf (see <see cref="AabbBvhBuilder.LevelsToLeaf"/>).</summary>
    internal static int LevelsToLeaf(int count)
    {
        int levels = 0;
        while (count > TriangleBvh.MaxLeafSize) { count = (count + 1) / 2; levels++; }
        return levels;
    }

    private static float BinScale(float lo, float hi) => Bins * 0.99999f / (hi - lo);

    private static int BinOf(float c, float lo, float scale)
    {
        int b = (int)((c - lo) * scale);
        return b < 0 ? 0 : b >= Bins ? Bins - 1 : b;
    }

    private struct Bin
    {
        public Vector128<float> Min, Max; // lanes x, y, z, unused
        public int Count;
    }

    /// <summary>Lowest-cost (Σ count·half-area) plane over the three axes; ties go to the lower axis, then plane.</summary>
    private (float Cost, int Axis, int Plane) BestBinnedSplit(int start, int count, Span<float> cb)
    {
        Span<float> scale = stackalloc float[3];
        bool any = false;
        for (int a = 0; a < 3; a++)
        {
            scale[a] = cb[3 + a] > cb[a] ? BinScale(cb[a], cb[3 + a]) : 0;
            if (!(scale[a] > 0) || !float.IsFinite(scale[a])) scale[a] = 0;
            any |= scale[a] > 0;
        }
        if (!any) return (NoSplit, -1, -1);

        Span<Bin> bins = stackalloc Bin[3 * Bins];
        var empty = new Bin { Min = Vector128.Create(float.PositiveInfinity), Max = Vector128.Create(float.NegativeInfinity) };
        bins.Fill(empty);
        Vector128<float> lo = Vector128.Create(cb[0], cb[1], cb[2], 0);
        Vector128<float> sc = Vector128.Create(scale[0], scale[1], scale[2], 0);
        Vector128<int> last = Vector128.Create(Bins - 1);
        ref float boxes = ref MemoryMarshal.GetArrayDataReference(_boxes);
        ref float cents = ref MemoryMarshal.GetArrayDataReference(_centroids);
        for (int k = start; k < start + count; k++)
        {
            int i = _items[k];
            Vector128<float> bmin = Vector128.LoadUnsafe(ref boxes, (nuint)(8 * i));
            Vector128<float> bmax = Vector128.LoadUnsafe(ref boxes, (nuint)(8 * i + 4));
            Vector128<float> c = Vector128.LoadUnsafe(ref cents, (nuint)(4 * i));
            // Truncation as in BinOf (arguments are ≥ 0 up to rounding, clamped anyway).
            Vector128<int> b = Vector128.Min(Vector128.Max(Vector128.ConvertToInt32((c - lo) * sc), Vector128<int>.Zero), last);
            for (int a = 0; a < 3; a++)
            {
                ref Bin bin = ref bins[a * Bins + b.GetElement(a)];
                bin.Min = Vector128.Min(bin.Min, bmin);
                bin.Max = Vector128.Max(bin.Max, bmax);
                bin.Count++;
            }
        }

        float bestCost = NoSplit;
        int bestAxis = -1, bestPlane = -1;
        Span<float> rightArea = stackalloc float[Bins];
        for (int a = 0; a < 3; a++)
        {
            if (scale[a] == 0) continue;
            Bin acc = empty;
            for (int b = Bins - 1; b > 0; b--)
            {
                Grow(ref acc, bins[a * Bins + b]);
                rightArea[b] = AreaOf(acc);
            }
            acc = empty;
            int leftN = 0;
            for (int plane = 1; plane < Bins; plane++)
            {
                Grow(ref acc, bins[a * Bins + plane - 1]);
                leftN += bins[a * Bins + plane - 1].Count;
                int rightN = count - leftN;
                if (leftN == 0 || rightN == 0) continue;
                float cost = leftN * AreaOf(acc) + rightN * rightArea[plane];
                if (cost < bestCost) { bestCost = cost; bestAxis = a; bestPlane = plane; }
            }
        }
        return (bestCost, bestAxis, bestPlane);
    }

    private static void Grow(ref Bin acc, in Bin bin)
    {
        acc.Min = Vector128.Min(acc.Min, bin.Min);
        acc.Max = Vector128.Max(acc.Max, bin.Max);
    }

    private static float AreaOf(in Bin b)
    {
        Vector128<float> e = b.Max - b.Min;
        float ex = e.GetElement(0), ey = e.GetElement(1), ez = e.GetElement(2);
        return ex < 0 ? 0 : HalfArea(ex, ey, ez);
    }

    /// <summary>In-place partition: items whose bin is below <paramref name="plane"/> first. Deterministic.</summary>
    private int Partition(int start, int count, int axis, int plane, Span<float> cb)
    {
        float lo = cb[axis], scale = BinScale(cb[axis], cb[3 + axis]);
        int i = start, j = start + count - 1;
        int[] items = _items;
        while (i <= j)
        {
            if (BinOf(_centroids[4 * items[i] + axis], lo, scale) < plane) i++;
            else (items[i], items[j]) = (items[j--], items[i]);
        }
        return i - start;
    }

    /// <summary>Object-median split along the widest centroid axis, ordered by (centroid, item) — a total order.</summary>
    private int MedianSplit(int start, int count, Span<float> cb)
    {
        float ex = cb[3] - cb[0], ey = cb[4] - cb[1], ez = cb[5] - cb[2];
        int axis = ex >= ey && ex >= ez ? 0 : ey >= ez ? 1 : 2;
        if (!(Math.Max(ex, Math.Max(ey, ez)) > 0)) axis = -1;
        Array.Sort(_items, start, count, new CentroidOrder(_centroids, axis));
        return count / 2;
    }

    private readonly struct CentroidOrder : IComparer<int>
    {
        private readonly float[] _centroids;
        private readonly int _axis;

        public CentroidOrder(float[] centroids, int axis) { _centroids = centroids; _axis = axis; }

        public int Compare(int x, int y)
        {
            if (_axis >= 0)
            {
                int c = _centroids[4 * x + _axis].CompareTo(_centroids[4 * y + _axis]);
                if (c != 0) return c;
            }
            return x.CompareTo(y);
        }
    }

    /// <summary>Depth-first renumbering into the final array, siblings adjacent, root at 0.</summary>
    private BlasNode[] Pack()
    {
        var output = new BlasNode[_temp.Length];
        var pending = new Stack<(int Temp, int Out)>();
        pending.Push((0, 0));
        int next = 1;
        while (pending.Count > 0)
        {
            (int t, int o) = pending.Pop();
            TempNode n = _temp[t];
            if (n.Count > 0)
            {
                output[o] = new BlasNode(n.MinX, n.MinY, n.MinZ, n.MaxX, n.MaxY, n.MaxZ, n.First, n.Count);
                continue;
            }
            int children = next;
            next += 2;
            output[o] = new BlasNode(n.MinX, n.MinY, n.MinZ, n.MaxX, n.MaxY, n.MaxZ, children, 0);
            pending.Push((n.Right, children + 1));
            pending.Push((n.Left, children));
        }
        Array.Resize(ref output, next);
        return output;
    }
}
