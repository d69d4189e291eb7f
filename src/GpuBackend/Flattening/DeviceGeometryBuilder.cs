using System;
using System.Collections.Generic;
using ILGPU.Runtime;
using XPrimeRay.GpuBackend.Kernels;
using XPrimeRay.GpuBackend.Traversal;
using XPrimeRay.RendererCore.Accel;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.GpuBackend.Flattening;

/// <summary>
/// The flattening step of a snapshot's geometry: <see cref="FlatTlas.Of"/> over its TLAS, the instance arrays as they are, and
/// every mesh's BLAS arrays (<see cref="TriangleBvh"/>'s own) concatenated, uploaded into one <see cref="DeviceGeometry"/>.
/// </summary>
public static class DeviceGeometryBuilder
{
    /// <summary>Uploads <paramref name="snapshot"/>'s geometry; <paramref name="owner"/> frees the buffers with the frame.</summary>
    public static DeviceGeometry Upload(Accelerator accelerator, SceneSnapshot snapshot, DeviceBuffers owner)
    {
        FlatTlas tlas = snapshot.GeometryTLAS is { } t ? FlatTlas.Of(t.Bvh)
            : new FlatTlas { Nodes = [], SlotBoxes = [], SlotItems = [], UnboundedBoxes = [], UnboundedItems = [] };
        var nodes = new List<BlasNode>();
        var corners = new List<float>();
        var slots = new List<int>();
        long[] ranges = new long[6 * Math.Max(1, snapshot.Meshes.Length)];
        double[] scales = new double[Math.Max(1, snapshot.Meshes.Length)];
        for (int m = 0; m < snapshot.Meshes.Length; m++)
        {
            TriangleBvh bvh = snapshot.Meshes[m];
            ranges[6 * m] = nodes.Count; ranges[6 * m + 1] = bvh.Nodes.Length;
            ranges[6 * m + 2] = corners.Count; ranges[6 * m + 3] = bvh.CornerGroups.Length;
            ranges[6 * m + 4] = slots.Count; ranges[6 * m + 5] = bvh.TriangleOrder.Length;
            nodes.AddRange(bvh.Nodes); corners.AddRange(bvh.CornerGroups); slots.AddRange(bvh.TriangleOrder);
            scales[m] = bvh.Scale;
        }
        InstanceSOA inst = snapshot.Instances;
        return new DeviceGeometry
        {
            TlasNodes = Up(accelerator, owner, tlas.Nodes),
            SlotBoxes = Up(accelerator, owner, tlas.SlotBoxes),
            SlotItems = Up(accelerator, owner, tlas.SlotItems),
            UnboundedBoxes = Up(accelerator, owner, tlas.UnboundedBoxes),
            UnboundedItems = Up(accelerator, owner, tlas.UnboundedItems),
            InstanceOfEntity = Up(accelerator, owner, snapshot.Geometry.InstanceIndex),
            Kind = Up(accelerator, owner, inst.Kind),
            MeshId = Up(accelerator, owner, inst.MeshId),
            LocalFromWorld = Up(accelerator, owner, inst.LocalFromWorld),
            ShapeParam = Up(accelerator, owner, inst.ShapeParam),
            BlasNodes = Up(accelerator, owner, nodes.ToArray()),
            BlasCorners = Up(accelerator, owner, corners.ToArray()),
            BlasSlots = Up(accelerator, owner, slots.ToArray()),
            BlasRanges = Up(accelerator, owner, ranges),
            BlasScale = Up(accelerator, owner, scales),
            HasTlas = snapshot.GeometryTLAS is null ? 0 : 1,
        };
    }

    private static ILGPU.ArrayView<T> Up<T>(Accelerator accelerator, DeviceBuffers owner, T[] data) where T : unmanaged =>
        // ILGPU 1.5.3 cannot allocate from an empty array; an empty buffer of the type is fine.
        owner.Keep(data.Length == 0 ? accelerator.Allocate1D<T>(0) : accelerator.Allocate1D(data)).View;
}
