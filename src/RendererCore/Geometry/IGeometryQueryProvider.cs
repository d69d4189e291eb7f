using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// The film pipeline's only way to reach scene geometry (charter §13.4): the internal two-level BVH
/// (<see cref="BVHGeometryQueryProvider"/>), its brute-force reference (<see cref="OfflineMeshQueryProvider"/>),
/// a host physics engine tomorrow. Implemented by structs.
/// </summary>
public interface IGeometryQueryProvider
{
    /// <summary>
    /// Closest hit along the segment's chord (smallest T; equal T: lowest instance index, then lowest triangle);
    /// <paramref name="candidates"/> receives the broadphase count.
    /// </summary>
    bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates);

    /// <summary>
    /// Conservative capsule test: false only if no surface point lies within <see cref="RaySeg.RadiusBound"/> of the
    /// chord — then the true curved path between A and B cannot touch any surface, and no refinement is needed.
    /// </summary>
    bool CapsuleTouchesSurface(in RaySeg segment);
}
