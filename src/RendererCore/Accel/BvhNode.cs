using System.Runtime.InteropServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel;

/// <summary>
/// One node of the flat <see cref="AabbBvh"/> node array. A leaf (<see cref="Count"/> &gt; 0) owns the
/// item slots [LeftOrFirst, LeftOrFirst + Count) of <see cref="AabbBvh.ItemOrder"/>; an interior node
/// (<see cref="Count"/> == 0) has its two children at LeftOrFirst and LeftOrFirst + 1.
/// </summary>
[StructLayout(LayoutKind.Sequential)]
public readonly struct BvhNode
{
    /// <summary>Union of the boxes of every item below this node.</summary>
    public readonly Aabb3 Bounds;
    /// <summary>Interior: index of the left child (the right one follows it). Leaf: first item slot.</summary>
    public readonly int LeftOrFirst;
    /// <summary>Number of items in a leaf; 0 marks an interior node.</summary>
    public readonly int Count;

    public BvhNode(Aabb3 bounds, int leftOrFirst, int count)
    {
        Bounds = bounds; LeftOrFirst = leftOrFirst; Count = count;
    }

    public bool IsLeaf => Count > 0;
}
