using ILGPU;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Traversal;

/// <summary>
/// One segment chord per thread against a snapshot's <see cref="DeviceGeometry"/>: the device Pass-2 chord test on its own,
/// for the agreement tests and the PTX check. <c>counts[index]</c> is the broadphase count, negated (−1 − count) for a miss;
/// <c>touches[index]</c> is 1 where the segment's capsule touches a surface.
/// </summary>
public static class GeometryHitKernel
{
    public static void ClosestHits(Index1D index, DeviceGeometry geometry, ArrayView<RaySeg> segments, ArrayView<GeometryHit> hits, ArrayView<int> counts,
        ArrayView<int> touches)
    {
        bool found = DeviceGeometryQuery.ClosestHit(in geometry, segments[index], out GeometryHit hit, out int candidates);
        hits[index] = hit;
        counts[index] = found ? candidates : -1 - candidates;
        touches[index] = DeviceGeometryQuery.CapsuleTouchesSurface(in geometry, segments[index]) ? 1 : 0;
    }
}
