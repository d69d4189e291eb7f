using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Accel;

/// <summary>
/// An <see cref="AabbBvh"/> as plain blittable arrays (what device kernels upload; a CPU walk could use them as they are):
/// the node array, the item box and item index of every leaf slot, and the unbounded items with their boxes, which every
/// query tests before the tree.
/// </summary>
public sealed class FlatTlas
{
    public required BvhNode[] Nodes { get; init; }
    /// <summary>The sanitised box of the item in each leaf slot (slot order, as <see cref="BvhNode.LeftOrFirst"/> indexes).</summary>
    public required Aabb3[] SlotBoxes { get; init; }
    /// <summary>The item index of each leaf slot.</summary>
    public required int[] SlotItems { get; init; }
    public required Aabb3[] UnboundedBoxes { get; init; }
    public required int[] UnboundedItems { get; init; }

    /// <summary>Copies <paramref name="bvh"/>'s arrays.</summary>
    public static FlatTlas Of(AabbBvh bvh)
    {
        int[] order = bvh.ItemOrder.ToArray(), unbounded = bvh.UnboundedItems.ToArray();
        return new FlatTlas
        {
            Nodes = bvh.Nodes.ToArray(),
            SlotBoxes = Array.ConvertAll(order, bvh.GetItemBounds),
            SlotItems = order,
            UnboundedBoxes = Array.ConvertAll(unbounded, bvh.GetItemBounds),
            UnboundedItems = unbounded,
        };
    }
}
