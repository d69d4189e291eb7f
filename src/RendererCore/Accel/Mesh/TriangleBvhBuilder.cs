using System;
using System.Collections.Generic;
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

    private readonly float[] _boxes;     // 6 per item: min x, y, z, max x, y, z
    private readonly float[] _centroids; // 3 per item (box centre)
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
        _boxes = boxes;
        _centroids = new float[3 * n];
        for (int i = 0; i < n; i++)
            for (int a = 0; a < 3; a++)
                _centroids[3 * i + a] = boxes[6 * i + a] * 0.5f + boxes[6 * i + 3 + a] * 0.5f;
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
        float x0 = float.PositiveInfinity, y0 = x0, z0 = x0, x1 = float.NegativeInfinity, y1 = x1, z1 = x1;
        float cx0 = x0, cy0 = x0, cz0 = x0, cx1 = x1, cy1 = x1, cz1 = x1;
        float[] boxes = _boxes, cents = _centroids;
        for (int k = start; k < start + count; k++)
        {
            int i = _items[k];
            int o = 6 * i;
            x0 = MathF.Min(x0, boxes[o]); y0 = MathF.Min(y0, boxes[o + 1]); z0 = MathF.Min(z0, boxes[o + 2]);
            x1 = MathF.Max(x1, boxes[o + 3]); y1 = MathF.Max(y1, boxes[o + 4]); z1 = MathF.Max(z1, boxes[o + 5]);
            int c = 3 * i;
            cx0 = MathF.Min(cx0, cents[c]); cy0 = MathF.Min(cy0, cents[c + 1]); cz0 = MathF.Min(cz0, cents[c + 2]);
            cx1 = MathF.Max(cx1, cents[c]); cy1 = MathF.Max(cy1, cents[c + 1]); cz1 = MathF.Max(cz1, cents[c + 2]);
        }
        node.MinX = x0; node.MinY = y0; node.MinZ = z0; node.MaxX = x1; node.MaxY = y1; node.MaxZ = z1;
        cb[0] = cx0; cb[1] = cy0; cb[2] = cz0; cb[3] = cx1; cb[4] = cy1; cb[5] = cz1;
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

    /// <summary>Lowest-cost (Σ count·half-area) plane over the three axes; ties go to the lower axis, then plane.</summary>
    private (float Cost, int Axis, int Plane) BestBinnedSplit(int start, int count, Span<float> cb)
    {
        Span<float> binBox = stackalloc float[3 * Bins * 6];
        Span<int> binCount = stackalloc int[3 * Bins];
        Span<float> rightArea = stackalloc float[Bins];
        Span<float> scale = stackalloc float[3];
        binBox.Clear();
        for (int j = 0; j < 3 * Bins; j++)
        {
            binBox.Slice(6 * j, 3).Fill(float.PositiveInfinity);
            binBox.Slice(6 * j + 3, 3).Fill(float.NegativeInfinity);
        }
        bool any = false;
        for (int a = 0; a < 3; a++)
        {
            scale[a] = cb[3 + a] > cb[a] ? BinScale(cb[a], cb[3 + a]) : 0;
            any |= scale[a] > 0 && float.IsFinite(scale[a]);
        }
        if (!any) return (NoSplit, -1, -1);

        float[] boxes = _boxes, cents = _centroids;
        for (int k = start; k < start + count; k++)
        {
            int i = _items[k];
            for (int a = 0; a < 3; a++)
            {
                int j = a * Bins + BinOf(cents[3 * i + a], cb[a], scale[a]);
                binCount[j]++;
                Span<float> bb = binBox.Slice(6 * j, 6);
                for (int c = 0; c < 3; c++)
                {
                    bb[c] = MathF.Min(bb[c], boxes[6 * i + c]);
                    bb[3 + c] = MathF.Max(bb[3 + c], boxes[6 * i + 3 + c]);
                }
            }
        }

        float bestCost = NoSplit;
        int bestAxis = -1, bestPlane = -1;
        Span<float> acc = stackalloc float[6];
        for (int a = 0; a < 3; a++)
        {
            if (!(scale[a] > 0) || !float.IsFinite(scale[a])) continue;
            Reset(acc);
            for (int b = Bins - 1; b > 0; b--)
            {
                Grow(acc, binBox.Slice(6 * (a * Bins + b), 6));
                rightArea[b] = AreaOf(acc);
            }
            Reset(acc);
            int leftN = 0;
            for (int plane = 1; plane < Bins; plane++)
            {
                Grow(acc, binBox.Slice(6 * (a * Bins + plane - 1), 6));
                leftN += binCount[a * Bins + plane - 1];
                int rightN = count - leftN;
                if (leftN == 0 || rightN == 0) continue;
                float cost = leftN * AreaOf(acc) + rightN * rightArea[plane];
                if (cost < bestCost) { bestCost = cost; bestAxis = a; bestPlane = plane; }
            }
        }
        return (bestCost, bestAxis, bestPlane);
    }

    private static void Reset(Span<float> box)
    {
        box.Slice(0, 3).Fill(float.PositiveInfinity);
        box.Slice(3, 3).Fill(float.NegativeInfinity);
    }

    private static void Grow(Span<float> acc, Span<float> box)
    {
        for (int c = 0; c < 3; c++)
        {
            acc[c] = MathF.Min(acc[c], box[c]);
            acc[3 + c] = MathF.Max(acc[3 + c], box[3 + c]);
        }
    }

    private static float AreaOf(Span<float> b) => b[0] > b[3] ? 0 : HalfArea(b[3] - b[0], b[4] - b[1], b[5] - b[2]);

    /// <summary>In-place partition: items whose bin is below <paramref name="plane"/> first. Deterministic.</summary>
    private int Partition(int start, int count, int axis, int plane, Span<float> cb)
    {
        float lo = cb[axis], scale = BinScale(cb[axis], cb[3 + axis]);
        int i = start, j = start + count - 1;
        int[] items = _items;
        while (i <= j)
        {
            if (BinOf(_centroids[3 * items[i] + axis], lo, scale) < plane) i++;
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
                int c = _centroids[3 * x + _axis].CompareTo(_centroids[3 * y + _axis]);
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
