using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel;

/// <summary>
/// Binned-SAH top-down builder for <see cref="AabbBvh"/>. Deterministic: the only inputs are the boxes
/// and item indices, every tie (axis, split plane, equal centroids) is broken towards the lower axis,
/// plane or item index, and partitions are stable.
/// </summary>
internal sealed class AabbBvhBuilder
{
    private const int Bins = AabbBvh.BinCount;

    private readonly Aabb3[] _boxes;
    private readonly Double3[] _centroids;
    private readonly int[] _items;
    private readonly int[] _scratch;
    private readonly BvhNode[] _nodes;
    private readonly Aabb3[] _binBoxes = new Aabb3[Bins];
    private readonly int[] _binCounts = new int[Bins];
    private readonly Aabb3[] _rightBoxes = new Aabb3[Bins];
    private int _nodeCount;
    private int _depth;

    /// <param name="boxes">Sanitised boxes indexed by item.</param>
    /// <param name="items">The finite, non-empty items to place in the tree (ascending).</param>
    private AabbBvhBuilder(Aabb3[] boxes, int[] items)
    {
        _boxes = boxes;
        _items = items;
        _scratch = new int[items.Length];
        _centroids = new Double3[boxes.Length];
        foreach (int i in items)
            _centroids[i] = boxes[i].Min * 0.5 + boxes[i].Max * 0.5; // halves first: no overflow near ±MaxValue
        _nodes = new BvhNode[Math.Max(1, 2 * items.Length - 1)];
    }

    /// <summary>Builds the tree; <paramref name="items"/> is reordered in place into leaf-slot order.</summary>
    public static (BvhNode[] Nodes, int Depth) Build(Aabb3[] boxes, int[] items)
    {
        if (items.Length == 0) return (Array.Empty<BvhNode>(), 0);
        var b = new AabbBvhBuilder(boxes, items);
        b._nodeCount = 1;
        b.BuildNode(0, 0, items.Length, 0);
        return (b._nodes.AsSpan(0, b._nodeCount).ToArray(), b._depth);
    }

    /// <summary>
    /// Number of halvings needed before <paramref name="count"/> items fit in a leaf. A median split
    /// always halves, so a node at depth d with n items can finish by depth d + LevelsToLeaf(n);
    /// keeping that ≤ <see cref="AabbBvh.MaxDepth"/> at every node is what bounds the tree depth.
    /// </summary>
    internal static int LevelsToLeaf(int count)
    {
        int levels = 0;
        while (count > AabbBvh.MaxLeafSize) { count = (count + 1) / 2; levels++; }
        return levels;
    }

    private void BuildNode(int nodeIndex, int start, int count, int depth)
    {
        Aabb3 bounds = Aabb3.Empty;
        Aabb3 centroidBounds = Aabb3.Empty;
        for (int k = start; k < start + count; k++)
        {
            bounds = Aabb3.Union(bounds, _boxes[_items[k]]);
            centroidBounds = centroidBounds.Include(_centroids[_items[k]]);
        }

        if (count <= AabbBvh.MaxLeafSize)
        {
            Array.Sort(_items, start, count); // leaf items visited in ascending index order
            _nodes[nodeIndex] = new BvhNode(bounds, start, count);
            if (depth > _depth) _depth = depth;
            return;
        }

        int leftCount = TrySahSplit(start, count, centroidBounds);
        if (leftCount > 0 && depth + 1 + LevelsToLeaf(Math.Max(leftCount, count - leftCount)) > AabbBvh.MaxDepth)
            leftCount = 0; // too lopsided this deep: the SAH choice could break the depth bound
        if (leftCount <= 0)
            leftCount = MedianSplit(start, count, centroidBounds);

        int left = _nodeCount;
        _nodeCount += 2;
        _nodes[nodeIndex] = new BvhNode(bounds, left, 0);
        BuildNode(left, start, leftCount, depth + 1);
        BuildNode(left + 1, start + leftCount, count - leftCount, depth + 1);
    }

    private static int BinOf(double c, double lo, double extent)
    {
        // (c − lo)/extent lies in [0, 1] exactly at the ends, so the min centroid lands in bin 0 and the
        // max in the last bin: every candidate plane then has items on both sides.
        int b = (int)((c - lo) / extent * Bins);
        return b >= Bins ? Bins - 1 : b;
    }

    /// <summary>Best binned-SAH split; returns the left count, or 0 when no finite-cost split exists.</summary>
    private int TrySahSplit(int start, int count, Aabb3 centroidBounds)
    {
        double bestCost = double.PositiveInfinity;
        int bestAxis = -1, bestPlane = -1;
        for (int axis = 0; axis < 3; axis++)
        {
            double lo = centroidBounds.Min[axis];
            double extent = centroidBounds.Max[axis] - lo;
            if (!(extent > 0) || !double.IsFinite(extent)) continue;

            Array.Fill(_binBoxes, Aabb3.Empty);
            Array.Clear(_binCounts);
            for (int k = start; k < start + count; k++)
            {
                int item = _items[k];
                int b = BinOf(_centroids[item][axis], lo, extent);
                _binBoxes[b] = Aabb3.Union(_binBoxes[b], _boxes[item]);
                _binCounts[b]++;
            }

            Aabb3 acc = Aabb3.Empty;
            for (int b = Bins - 1; b > 0; b--)
            {
                acc = Aabb3.Union(acc, _binBoxes[b]);
                _rightBoxes[b] = acc;
            }

            Aabb3 leftBox = Aabb3.Empty;
            int leftN = 0;
            for (int plane = 1; plane < Bins; plane++)
            {
                leftBox = Aabb3.Union(leftBox, _binBoxes[plane - 1]);
                leftN += _binCounts[plane - 1];
                int rightN = count - leftN;
                if (leftN == 0 || rightN == 0) continue;
                double cost = leftN * leftBox.SurfaceArea() + rightN * _rightBoxes[plane].SurfaceArea();
                if (cost < bestCost) { bestCost = cost; bestAxis = axis; bestPlane = plane; }
            }
        }
        if (bestAxis < 0) return 0;

        double bLo = centroidBounds.Min[bestAxis];
        double bExtent = centroidBounds.Max[bestAxis] - bLo;
        int nLeft = 0, nRight = 0;
        for (int k = start; k < start + count; k++)
        {
            int item = _items[k];
            if (BinOf(_centroids[item][bestAxis], bLo, bExtent) < bestPlane) _items[start + nLeft++] = item;
            else _scratch[nRight++] = item;
        }
        Array.Copy(_scratch, 0, _items, start + nLeft, nRight);
        return nLeft;
    }

    /// <summary>Object-median split along the widest centroid axis; equal keys fall back to item index.</summary>
    private int MedianSplit(int start, int count, Aabb3 centroidBounds)
    {
        Double3 e = centroidBounds.Extent;
        int axis = e.X >= e.Y && e.X >= e.Z ? 0 : e.Y >= e.Z ? 1 : 2;
        if (!(e[axis] > 0)) axis = -1; // all centroids coincide: split by index alone
        Array.Sort(_items, start, count, new CentroidOrder(_centroids, axis));
        return count / 2;
    }

    /// <summary>Total order (centroid[axis], index); axis −1 orders by index only.</summary>
    private readonly struct CentroidOrder : IComparer<int>
    {
        private readonly Double3[] _centroids;
        private readonly int _axis;

        public CentroidOrder(Double3[] centroids, int axis) { _centroids = centroids; _axis = axis; }

        public int Compare(int x, int y)
        {
            if (_axis >= 0)
            {
                int c = _centroids[x][_axis].CompareTo(_centroids[y][_axis]);
                if (c != 0) return c;
            }
            return x.CompareTo(y);
        }
    }
}
