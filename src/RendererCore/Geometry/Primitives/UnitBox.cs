using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>Axis-aligned cube with half-extents 0.5 centred at the local origin.</summary>
public static class UnitBox
{
    /// <summary>Half-extent along each axis.</summary>
    public const double HalfExtent = 0.5;

    /// <summary>Local bounds [−0.5, 0.5]³.</summary>
    public static Aabb3 LocalBounds => new(new Double3(-0.5, -0.5, -0.5), new Double3(0.5, 0.5, 0.5));

    /// <summary>
    /// First crossing of origin + t·delta, t ∈ [tMin, tMax], with the box surface (entry, or exit when the
    /// segment starts inside). The normal is the outward normal of the face hit; at an edge or corner the
    /// lowest axis among those tied wins. On the face with normal axis k, U and V are the coordinates along
    /// axes (k+1) mod 3 and (k+2) mod 3, shifted to [0, 1].
    /// </summary>
    /// <remarks>
    /// Slab method using divisions rather than a precomputed reciprocal, so a zero component of delta is
    /// handled explicitly (inside the slab or a miss) and never produces 0·∞ = NaN; a face touched along
    /// its edge counts as hit (closed box).
    /// </remarks>
    public static bool Intersect(Double3 origin, Double3 delta, double tMin, double tMax, out PrimitiveHit hit)
    {
        hit = default;
        if (delta == Double3.Zero) return false;
        double tEnter = double.NegativeInfinity, tExit = double.PositiveInfinity;
        int enterAxis = -1, exitAxis = -1;
        for (int axis = 0; axis < 3; axis++)
        {
            double o = origin[axis], d = delta[axis];
            if (d == 0)
            {
                if (o < -HalfExtent || o > HalfExtent) return false;
                continue;
            }
            double ta = (-HalfExtent - o) / d, tb = (HalfExtent - o) / d;
            double near = Math.Min(ta, tb), far = Math.Max(ta, tb);
            if (near > tEnter) { tEnter = near; enterAxis = axis; }
            if (far < tExit) { tExit = far; exitAxis = axis; }
        }
        if (!(tEnter <= tExit)) return false;

        double t;
        int faceAxis;
        double outward; // sign of the face normal along faceAxis
        if (tEnter >= tMin && tEnter <= tMax) { t = tEnter; faceAxis = enterAxis; outward = delta[enterAxis] > 0 ? -1 : 1; }
        else if (tExit >= tMin && tExit <= tMax) { t = tExit; faceAxis = exitAxis; outward = delta[exitAxis] > 0 ? 1 : -1; }
        else return false;

        Double3 p = origin + delta * t;
        double px = faceAxis == 0 ? outward * HalfExtent : ScalarMath.Clamp(p.X, -HalfExtent, HalfExtent);
        double py = faceAxis == 1 ? outward * HalfExtent : ScalarMath.Clamp(p.Y, -HalfExtent, HalfExtent);
        double pz = faceAxis == 2 ? outward * HalfExtent : ScalarMath.Clamp(p.Z, -HalfExtent, HalfExtent);
        var onFace = new Double3(px, py, pz);
        Double3 n = faceAxis == 0 ? new Double3(outward, 0, 0) : faceAxis == 1 ? new Double3(0, outward, 0) : new Double3(0, 0, outward);
        hit = new PrimitiveHit(t, n, onFace[(faceAxis + 1) % 3] + HalfExtent, onFace[(faceAxis + 2) % 3] + HalfExtent);
        return true;
    }
}
