using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Geometry.Primitives;

/// <summary>
/// Tolerance policy of the analytic primitives. The intersection routines themselves add no hidden
/// epsilon: they report exact-arithmetic roots (computed stably) inside the closed range [tMin, tMax],
/// and treat a tangent touch as a hit. Avoiding re-hitting the surface a segment starts on is the
/// caller's job, done by raising tMin with <see cref="SelfIntersectionTMin"/>.
/// </summary>
public static class PrimitiveEpsilon
{
    /// <summary>
    /// Relative size of the surface-offset band. A hit point carries a rounding error of a few ulps of
    /// its coordinates (~1e-16 relative), grown by the world↔local transforms and the chain of segment
    /// steps; 1e-9 leaves a margin of ~10⁶ over that while staying far below any geometric feature size
    /// (charter precision: flat rays straight to ~1e-12 relative, so 1e-9 never hides a real hit).
    /// </summary>
    public const double Relative = 1e-9;

    /// <summary>
    /// tMin to use for a local segment that starts on (or within rounding of) a surface: the parameter
    /// at which the segment has moved <see cref="Relative"/>·(1 + |origin|∞) away from its start.
    /// Returns +∞ for a zero delta (a degenerate segment can hit nothing).
    /// </summary>
    public static double SelfIntersectionTMin(Double3 localOrigin, Double3 localDelta)
    {
        double len = localDelta.Length();
        return len > 0 ? Relative * (1 + localOrigin.MaxAbsComponent()) / len : double.PositiveInfinity;
    }
}
