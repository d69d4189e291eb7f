using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>Sphere of radius 1 centred at the local origin; implicit function |p|² − 1.</summary>
public static class UnitSphere
{
    /// <summary>Local bounds [−1, 1]³.</summary>
    public static Aabb3 LocalBounds => new(new Double3(-1, -1, -1), new Double3(1, 1, 1));

    /// <summary>
    /// First crossing of the segment origin + t·delta, t ∈ [tMin, tMax], with the sphere, from outside or
    /// inside; the normal is always the outward one (dot(normal, delta) &gt; 0 means the segment exits).
    /// U = φ/2π with φ = atan2(z, x) ∈ [0, 2π); V = 1/2 + asin(y)/π (0 at −y, 1 at +y).
    /// </summary>
    /// <remarks>
    /// Solves a t² + 2b t + c = 0 (a = d·d, b = o·d, c = o·o − 1) without cancellation: the discriminant
    /// is formed as a·(1 − |f|²) with f = o − (b/a)·d the foot of the perpendicular from the centre, which
    /// stays accurate when the origin is far away, and the roots as q/a and c/q with q = −(b + sign(b)√disc).
    /// A tangent touch (disc = 0) counts as a hit.
    /// </remarks>
    public static bool Intersect(Double3 origin, Double3 delta, double tMin, double tMax, out PrimitiveHit hit)
    {
        hit = default;
        double a = Double3.Dot(delta, delta);
        if (!(a > 0)) return false;
        double b = Double3.Dot(origin, delta);
        Double3 f = origin - delta * (b / a);
        double disc = a * (1 - Double3.Dot(f, f));
        if (!(disc >= 0)) return false;

        double c = Double3.Dot(origin, origin) - 1;
        double sq = Math.Sqrt(disc);
        double q = -(b + (b >= 0 ? sq : -sq));
        double t0, t1;
        if (q == 0) { t0 = t1 = 0; } // b = 0 and disc = 0: origin on the sphere, moving tangentially
        else
        {
            t0 = q / a;
            t1 = c / q;
            if (t0 > t1) (t0, t1) = (t1, t0);
        }

        double t;
        if (t0 >= tMin && t0 <= tMax) t = t0;
        else if (t1 >= tMin && t1 <= tMax) t = t1;
        else return false;

        Double3 n = (origin + delta * t).Normalized();
        double phi = Math.Atan2(n.Z, n.X);
        if (phi < 0) phi += 2 * Math.PI;
        double u = phi / (2 * Math.PI);
        double v = 0.5 + Math.Asin(ScalarMath.Clamp(n.Y, -1.0, 1.0)) / Math.PI;
        hit = new PrimitiveHit(t, n, u >= 1 ? 0 : u, v);
        return true;
    }
}
