using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>Flat ring in the local plane y = 0 between an inner radius ri ∈ [0, 1) and outer radius 1; two-sided.</summary>
public static class Annulus
{
    /// <summary>Local bounds [−1, 1] × [0, 0] × [−1, 1] (zero thickness), whatever the inner radius.</summary>
    public static Aabb3 LocalBounds => new(new Double3(-1, 0, -1), new Double3(1, 0, 1));

    /// <summary>
    /// Crossing of origin + t·delta, t ∈ [tMin, tMax], with the ring ri ≤ √(x² + z²) ≤ 1 (both edges
    /// included). Normal and parallel rules as <see cref="GroundPlane"/> (always +y; parallel never hits).
    /// U = φ/2π with φ = atan2(z, x) ∈ [0, 2π); V = (r − ri)/(1 − ri), 0 on the inner edge, 1 on the outer.
    /// innerRadius must lie in [0, 1); the scene loader validates it, not this hot path.
    /// </summary>
    public static bool Intersect(Double3 origin, Double3 delta, double innerRadius, double tMin, double tMax,
                                 out PrimitiveHit hit)
    {
        hit = default;
        if (!GroundPlane.PlaneCrossing(origin, delta, tMin, tMax, out double t, out double x, out double z)) return false;
        double r2 = x * x + z * z;
        if (r2 > 1 || r2 < innerRadius * innerRadius) return false;
        double phi = Math.Atan2(z, x);
        if (phi < 0) phi += 2 * Math.PI;
        double u = phi / (2 * Math.PI);
        double v = (Math.Sqrt(r2) - innerRadius) / (1 - innerRadius);
        hit = new PrimitiveHit(t, Double3.UnitY, u >= 1 ? 0 : u, ScalarMath.Clamp(v, 0.0, 1.0));
        return true;
    }
}
