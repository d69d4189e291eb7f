using ILGPU;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>
/// One straight segment per thread against one <see cref="DeviceBlas"/>: the device traversal on its own, for the oracle tests
/// and the PTX check. A miss is written as triangle −1.
/// </summary>
public static class BlasHitKernel
{
    public static void ClosestHits(Index1D index, DeviceBlas blas, ArrayView<Double3> starts, ArrayView<Double3> ends, ArrayView<MeshHit> hits)
    {
        hits[index] = BlasTraversal.ClosestHit(in blas, starts[index], ends[index], out MeshHit hit) ? hit : new MeshHit(-1, 0, 0, 0);
    }
}
