using ILGPU;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.RendererCore.Accel.Mesh;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>
/// One <see cref="TriangleBvh"/> on the device: the CPU's own flat arrays uploaded as they are (32-byte binary nodes, leaf
/// corners in <see cref="WatertightBatch"/> groups of four slots, the mesh triangle of every slot) and the slab pad's scale.
/// No second build and no re-layout: the device walks the very tree the CPU walks.
/// </summary>
public struct DeviceBlas
{
    public ArrayView<BlasNode> Nodes;
    public ArrayView<float> Corners;
    public ArrayView<int> SlotTriangles;
    public double Scale;

    /// <summary>Uploads <paramref name="bvh"/>'s arrays; <paramref name="owner"/> frees them with the frame.</summary>
    public static DeviceBlas Upload(Accelerator accelerator, TriangleBvh bvh, DeviceBuffers owner) => new()
    {
        Nodes = owner.Keep(accelerator.Allocate1D(bvh.Nodes.ToArray())).View,
        Corners = owner.Keep(accelerator.Allocate1D(bvh.CornerGroups.ToArray())).View,
        SlotTriangles = owner.Keep(accelerator.Allocate1D(bvh.TriangleOrder.ToArray())).View,
        Scale = bvh.Scale,
    };
}
