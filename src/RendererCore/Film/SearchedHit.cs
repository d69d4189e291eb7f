using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// What a Pass-2 that ran elsewhere (a GPU kernel's chord search, <see cref="ISearchedRaySource{TStart}"/>) found for one
/// camera ray: the fields of <see cref="RayHitSearch{TTransport, TStart, TGeometry}"/> that shading, AOVs and counters read.
/// Only for rays whose search refined nothing (no segment's capsule touched a surface while bending more than τ), so the
/// ray spent no refinement budget.
/// </summary>
public struct SearchedHit
{
    public bool Hit;
    public GeometryHit HitInfo;
    /// <summary>The hit chord's direction and start.</summary>
    public Double3 HitDirection, HitPieceStart;
    /// <summary>The transport's state at <see cref="HitPieceStart"/> where it is a ray (GRIN paths; zero otherwise): mirrors and glass reflect the path's tangent at the hit, rebuilt from it (<see cref="ArrivingDirection"/>).</summary>
    public Transport.RayState3 HitPieceRay;
    public double PathToHit;
    /// <summary>Index of the hit segment in the chain, the steps taken up to its end, and its universe.</summary>
    public int HitSegment, HitSteps, HitUniverse;
    /// <summary>Broadphase candidates over the ray's tested segments.</summary>
    public long Candidates;
}
