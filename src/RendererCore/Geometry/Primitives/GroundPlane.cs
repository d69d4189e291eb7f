using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>The infinite plane y = 0 of the local frame, two-sided.</summary>
public static class GroundPlane
{
    /// <summary>
    /// <see cref="Aabb3.Infinite"/>. Do not push it through <see cref="Affine3.TransformBox"/> (0·∞ = NaN):
    /// its world bounds are infinite too; see <see cref="LocalPrimitive.WorldBounds"/>.
    /// </summary>
    public static Aabb3 LocalBounds => Aabb3.Infinite;

    /// <summary>
    /// Crossing of origin + t·delta, t ∈ [tMin, tMax], with y = 0. The normal is always +y, whichever
    /// side the segment comes from; the caller flips it for back-side hits (dot(normal, delta) &gt; 0).
    /// A segment parallel to the plane (delta.y = 0) never hits, even when it lies in the plane.
    /// U = x, V = z of the hit point (local units, unbounded).
    /// </summary>
    public static bool Intersect(Double3 origin, Double3 delta, double tMin, double tMax, out PrimitiveHit hit)
    {
        hit = default;
        if (!PlaneCrossing(origin, delta, tMin, tMax, out double t, out double x, out double z)) return false;
        hit = new PrimitiveHit(t, Double3.UnitY, x, z);
        return true;
    }

    /// <summary>Shared by the planar primitives: parameter and in-plane coordinates of the y = 0 crossing.</summary>
    internal static bool PlaneCrossing(Double3 origin, Double3 delta, double tMin, double tMax,
                                       out double t, out double x, out double z)
    {
        x = z = 0;
        t = delta.Y == 0 ? double.NaN : -origin.Y / delta.Y;
        if (!(t >= tMin && t <= tMax)) return false; // NaN (parallel) fails too
        x = origin.X + delta.X * t;
        z = origin.Z + delta.Z * t;
        return true;
    }
}
