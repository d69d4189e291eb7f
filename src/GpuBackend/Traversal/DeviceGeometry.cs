using ILGPU;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>
/// A snapshot's geometry on the device (built by <see cref="Flattening.DeviceGeometryBuilder"/>): the TLAS as a
/// <see cref="FlatTlas"/>, the instances' kinds, meshes, inverse transforms and shape parameters, and every mesh's BLAS arrays
/// concatenated (per-mesh offsets; node and slot indices inside a BLAS stay relative to it).
/// </summary>
public struct DeviceGeometry
{
    public ArrayView<BvhNode> TlasNodes;
    public ArrayView<Aabb3> SlotBoxes;
    public ArrayView<int> SlotItems;
    public ArrayView<Aabb3> UnboundedBoxes;
    public ArrayView<int> UnboundedItems;
    /// <summary>The instance of each TLAS item (geometry entity).</summary>
    public ArrayView<int> InstanceOfEntity;

    public ArrayView<PrimitiveKind> Kind;
    public ArrayView<int> MeshId;
    public ArrayView<Affine3> LocalFromWorld;
    public ArrayView<double> ShapeParam;

    public ArrayView<BlasNode> BlasNodes;
    public ArrayView<float> BlasCorners;
    public ArrayView<int> BlasSlots;
    /// <summary>Per mesh: first node, node count, first corner float, corner floats, first slot, slots.</summary>
    public ArrayView<long> BlasRanges;
    public ArrayView<double> BlasScale;

    /// <summary>1 when the snapshot has a geometry TLAS (the CPU provider answers "no hit" without one).</summary>
    public int HasTlas;

    /// <summary>The BLAS of mesh <paramref name="mesh"/> as views into the concatenated arrays.</summary>
    public readonly DeviceBlas Blas(int mesh)
    {
        long r = 6L * mesh;
        return new DeviceBlas
        {
            Nodes = BlasNodes.SubView(BlasRanges[r], BlasRanges[r + 1]),
            Corners = BlasCorners.SubView(BlasRanges[r + 2], BlasRanges[r + 3]),
            SlotTriangles = BlasSlots.SubView(BlasRanges[r + 4], BlasRanges[r + 5]),
            Scale = BlasScale[mesh],
        };
    }
}
