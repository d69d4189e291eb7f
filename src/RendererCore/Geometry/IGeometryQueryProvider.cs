using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// The film pipeline's only way to reach scene geometry (charter §13.4): internal analytic/BVH geometry
/// today, a host physics engine or a brute-force reference tomorrow. Implemented by structs.
/// </summary>
public interface IGeometryQueryProvider
{
    /// <summary>Closest hit along the segment's chord; <paramref name="candidates"/> receives the broadphase count.</summary>
    bool ClosestHit(in RaySeg segment, out GeometryHit hit, out int candidates);
}
