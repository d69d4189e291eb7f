using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel;

/// <summary>
/// Immutable bounding-volume hierarchy over an array of entity boxes (the machinery behind FieldTLAS
/// and GeometryTLAS). Built by binned SAH (<see cref="BinCount"/> bins, leaves of at most
/// <see cref="MaxLeafSize"/> items) into a flat <see cref="BvhNode"/> array traversed with a fixed
/// stack; queries never allocate.
/// </summary>
/// <remarks>
/// <para><b>Box classes.</b> Each input box is first sanitised: a NaN bound (e.g. from transforming an
/// infinite box, 0·∞) is widened to ∓∞ on that side, so a malformed box can only produce spurious
/// candidates, never missed ones. Then:
/// empty boxes (<see cref="Aabb3.IsEmpty"/>) are never reported;
/// unbounded boxes (any non-finite bound, e.g. <see cref="Aabb3.Infinite"/> for an infinite plane) are kept
/// out of the tree — their infinite area would wreck the SAH — in the <see cref="UnboundedItems"/> list,
/// which every query tests;
/// all other boxes (including zero-extent ones) go into the tree.</para>
/// <para><b>Exactness.</b> An item is reported iff its sanitised box passes the query predicate
/// (<see cref="Aabb3.Contains"/> or <see cref="Aabb3.OverlapsSegment"/>), the very predicate a brute-force
/// loop would apply. Node culling uses the same predicate on the node box; both predicates are monotone
/// under box inclusion even in floating point, so culling never loses an item. Each item is reported
/// at most once.</para>
/// <para><b>Visiting order</b> (deterministic for a given tree and query): unbounded items first in ascending
/// index order, then the tree depth first. <see cref="QueryPoint"/> descends left child before right;
/// <see cref="QuerySegment"/> descends first into the child whose box centre lies less far along b − a
/// (a rough front-to-back order, ties to the left). Within a leaf items come in ascending index order.
/// Collected and sorted, results do not depend on this order.</para>
/// <para><b>Depth.</b> The builder guarantees depth ≤ <see cref="MaxDepth"/> (root at depth 0): wherever a
/// SAH split is too lopsided to finish within the bound, it uses an object-median split instead, which
/// halves the node; traversal therefore needs a stack of only <see cref="MaxDepth"/> entries.</para>
/// </remarks>
public sealed class AabbBvh
{
    /// <summary>Upper bound on the depth of any leaf (root = 0); also the traversal stack size.</summary>
    public const int MaxDepth = 64;
    /// <summary>Largest number of items in one leaf.</summary>
    public const int MaxLeafSize = 4;
    /// <summary>Number of SAH bins per axis.</summary>
    public const int BinCount = 16;

    private readonly Aabb3[] _itemBoxes;
    private readonly BvhNode[] _nodes;
    private readonly int[] _itemOrder;
    private readonly Aabb3[] _slotBoxes;
    private readonly int[] _unbounded;
    private readonly Aabb3[] _unboundedBoxes;
    /// <summary>One item whose box is the whole tree's (or its only unbounded or empty box): a segment query is that box's test.</summary>
    private readonly bool _singleItem;

    private AabbBvh(Aabb3[] itemBoxes, BvhNode[] nodes, int depth, int[] itemOrder, int[] unbounded)
    {
        _itemBoxes = itemBoxes;
        _nodes = nodes;
        Depth = depth;
        _itemOrder = itemOrder;
        _unbounded = unbounded;
        // Copies in visiting order keep the leaf loops on contiguous memory.
        _slotBoxes = Array.ConvertAll(itemOrder, i => itemBoxes[i]);
        _unboundedBoxes = Array.ConvertAll(unbounded, i => itemBoxes[i]);
        Aabb3 all = nodes.Length > 0 ? nodes[0].Bounds : Aabb3.Empty;
        foreach (Aabb3 b in _unboundedBoxes) all = Aabb3.Union(all, b);
        Bounds = all;
        _singleItem = itemBoxes.Length == 1 && (nodes.Length == 0
            || (nodes.Length == 1 && nodes[0].Count == 1 && nodes[0].Bounds.Min == itemBoxes[0].Min && nodes[0].Bounds.Max == itemBoxes[0].Max));
    }

    /// <summary>Builds the hierarchy over <paramref name="boxes"/>; item i is the box at index i.</summary>
    public static AabbBvh Build(ReadOnlySpan<Aabb3> boxes)
    {
        var sanitized = new Aabb3[boxes.Length];
        int bounded = 0, unbounded = 0;
        for (int i = 0; i < boxes.Length; i++)
        {
            Aabb3 b = Sanitize(boxes[i]);
            sanitized[i] = b;
            if (b.IsEmpty) continue;
            if (b.Min.IsFinite() && b.Max.IsFinite()) bounded++; else unbounded++;
        }

        int[] treeItems = new int[bounded];
        int[] unboundedItems = new int[unbounded];
        bounded = unbounded = 0;
        for (int i = 0; i < sanitized.Length; i++)
        {
            Aabb3 b = sanitized[i];
            if (b.IsEmpty) continue;
            if (b.Min.IsFinite() && b.Max.IsFinite()) treeItems[bounded++] = i; else unboundedItems[unbounded++] = i;
        }

        (BvhNode[] nodes, int depth) = AabbBvhBuilder.Build(sanitized, treeItems);
        return new AabbBvh(sanitized, nodes, depth, treeItems, unboundedItems);
    }

    /// <summary>Replaces NaN bounds by the widest value on that side (−∞ for Min, +∞ for Max).</summary>
    public static Aabb3 Sanitize(Aabb3 b) => new(
        new Double3(double.IsNaN(b.Min.X) ? double.NegativeInfinity : b.Min.X,
                    double.IsNaN(b.Min.Y) ? double.NegativeInfinity : b.Min.Y,
                    double.IsNaN(b.Min.Z) ? double.NegativeInfinity : b.Min.Z),
        new Double3(double.IsNaN(b.Max.X) ? double.PositiveInfinity : b.Max.X,
                    double.IsNaN(b.Max.Y) ? double.PositiveInfinity : b.Max.Y,
                    double.IsNaN(b.Max.Z) ? double.PositiveInfinity : b.Max.Z));

    /// <summary>Number of items the tree was built over (including empty and unbounded ones).</summary>
    public int ItemCount => _itemBoxes.Length;

    /// <summary>Depth of the deepest leaf (root = 0); always ≤ <see cref="MaxDepth"/>.</summary>
    public int Depth { get; }

    /// <summary>Union of every non-empty item box (infinite when any item is unbounded).</summary>
    public Aabb3 Bounds { get; }

    /// <summary>Flat node array; the root is node 0. Empty when no item has a finite non-empty box.</summary>
    public ReadOnlySpan<BvhNode> Nodes => _nodes;

    /// <summary>Item indices in leaf-slot order (what <see cref="BvhNode.LeftOrFirst"/> of a leaf indexes).</summary>
    public ReadOnlySpan<int> ItemOrder => _itemOrder;

    /// <summary>Items with an unbounded box, ascending; tested by every query rather than stored in the tree.</summary>
    public ReadOnlySpan<int> UnboundedItems => _unbounded;

    /// <summary>The sanitised box of item <paramref name="itemIndex"/>, as the queries see it.</summary>
    public Aabb3 GetItemBounds(int itemIndex) => _itemBoxes[itemIndex];

    /// <summary>Visits every item whose box contains <paramref name="p"/> (boundary included).</summary>
    /// <returns>False if the visitor stopped the query early.</returns>
    public bool QueryPoint<TVisitor>(Double3 p, ref TVisitor visitor) where TVisitor : struct, IBvhVisitor
    {
        var test = new PointTest(p);
        return Traverse(ref test, ref visitor);
    }

    /// <summary>
    /// Visits every item whose box, grown by <paramref name="radius"/> (≥ 0), meets the segment a→b —
    /// a conservative test for the capsule of that radius around the segment.
    /// </summary>
    /// <returns>False if the visitor stopped the query early.</returns>
    public bool QuerySegment<TVisitor>(Double3 a, Double3 b, double radius, ref TVisitor visitor)
        where TVisitor : struct, IBvhVisitor
    {
        var test = new SegmentTest(a, b, radius);
        return Traverse(ref test, ref visitor);
    }

    /// <summary>
    /// Writes the items whose box contains <paramref name="p"/> into <paramref name="output"/> in visiting order.
    /// </summary>
    /// <returns>
    /// The total number of matching items. If it exceeds <c>output.Length</c> the result was truncated:
    /// only the first <c>output.Length</c> items (in visiting order) were written.
    /// </returns>
    public int CollectPoint(Double3 p, Span<int> output)
    {
        var test = new PointTest(p);
        return Collect(ref test, output);
    }

    /// <summary>Segment counterpart of <see cref="CollectPoint"/>, same truncation contract.</summary>
    public int CollectSegment(Double3 a, Double3 b, double radius, Span<int> output)
    {
        // A scene of one instance: the walk would apply the same test to the same box (the root's, or the unbounded
        // list's; an empty box fails it), so apply it directly.
        if (_singleItem)
        {
            if (!_itemBoxes[0].OverlapsSegment(a, b, radius)) return 0;
            if (output.Length > 0) output[0] = 0;
            return 1;
        }
        var test = new SegmentTest(a, b, radius);
        return Collect(ref test, output);
    }

    private unsafe int Collect<TTest>(ref TTest test, Span<int> output) where TTest : struct, IBoxTest
    {
        // A pointer rather than a Span field: a ref struct cannot be a generic argument on net8.0.
        fixed (int* ptr = output)
        {
            var sink = new CollectVisitor(ptr, output.Length);
            Traverse(ref test, ref sink);
            return sink.Count;
        }
    }

    // SkipLocalsInit: the stack is read only below sp, where it was written; zeroing it cost every TLAS query.
    [SkipLocalsInit]
    private bool Traverse<TTest, TVisitor>(ref TTest test, ref TVisitor visitor)
        where TTest : struct, IBoxTest where TVisitor : struct, IBvhVisitor
    {
        Aabb3[] ub = _unboundedBoxes;
        for (int k = 0; k < ub.Length; k++)
            if (test.Hit(in ub[k]) && !visitor.Visit(_unbounded[k])) return false;

        BvhNode[] nodes = _nodes;
        if (nodes.Length == 0 || !test.Hit(in nodes[0].Bounds)) return true;

        Aabb3[] slotBoxes = _slotBoxes;
        int[] order = _itemOrder;
        Span<int> stack = stackalloc int[MaxDepth]; // ≤ one pending sibling per level of the current path
        int sp = 0;
        int current = 0;
        while (true)
        {
            ref readonly BvhNode node = ref nodes[current];
            if (node.Count > 0)
            {
                int end = node.LeftOrFirst + node.Count;
                // A leaf of one item whose box is the leaf's own (a scene of one instance): the node's test, which passed, was the item's.
                if (node.Count == 1 && slotBoxes[node.LeftOrFirst].Min == node.Bounds.Min && slotBoxes[node.LeftOrFirst].Max == node.Bounds.Max)
                {
                    if (!visitor.Visit(order[node.LeftOrFirst])) return false;
                }
                else
                {
                    for (int s = node.LeftOrFirst; s < end; s++)
                        if (test.Hit(in slotBoxes[s]) && !visitor.Visit(order[s])) return false;
                }
            }
            else
            {
                int left = node.LeftOrFirst;
                ref readonly Aabb3 lb = ref nodes[left].Bounds;
                ref readonly Aabb3 rb = ref nodes[left + 1].Bounds;
                bool hitL = test.Hit(in lb), hitR = test.Hit(in rb);
                if (hitL && hitR)
                {
                    bool rightFirst = test.RightFirst(in lb, in rb);
                    stack[sp++] = rightFirst ? left : left + 1;
                    current = rightFirst ? left + 1 : left;
                    continue;
                }
                if (hitL) { current = left; continue; }
                if (hitR) { current = left + 1; continue; }
            }
            if (sp == 0) return true;
            current = stack[--sp];
        }
    }

    private interface IBoxTest
    {
        bool Hit(in Aabb3 box);
        bool RightFirst(in Aabb3 left, in Aabb3 right);
    }

    private readonly struct PointTest : IBoxTest
    {
        private readonly Double3 _p;
        public PointTest(Double3 p) { _p = p; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Hit(in Aabb3 box) => box.Contains(_p);

        public bool RightFirst(in Aabb3 left, in Aabb3 right) => false;
    }

    private readonly struct SegmentTest : IBoxTest
    {
        private readonly Double3 _a, _b, _d;
        private readonly double _radius;
        public SegmentTest(Double3 a, Double3 b, double radius) { _a = a; _b = b; _d = b - a; _radius = radius; }

        [MethodImpl(MethodImplOptions.AggressiveInlining)]
        public bool Hit(in Aabb3 box) => box.OverlapsSegment(_a, _b, _radius);

        // Comparing (min + max) avoids the halving; only the sign matters.
        public bool RightFirst(in Aabb3 left, in Aabb3 right) =>
            Double3.Dot(right.Min + right.Max - left.Min - left.Max, _d) < 0;
    }
}
