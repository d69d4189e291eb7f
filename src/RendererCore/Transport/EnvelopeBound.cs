using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// The RadiusBound of a curved segment. If a path of arc length L has curvature ≤ K everywhere, then its
/// deviation g(s) from the uniformly parameterised chord point satisfies g(0) = g(L) = 0 and |g''| ≤ K,
/// so |g(s)| ≤ K·s(L − s)/2 ≤ K·L²/8: the path lies in the capsule of radius K·L²/8 around the chord.
/// A path that starts at A and ends at B after length L cannot leave the box around A and B grown by L/2,
/// so K is taken from the curvature grid over that box (and from the curvatures seen at the steps).
/// Where K is infinite (an index formula with a pole, ∇n unbounded) the capsule bound is useless, and the bound
/// falls back to one that needs no curvature at all: every point P of a path of length L from A to B has
/// |PA| + |PB| ≤ L, so the path lies in the ellipsoid with foci A, B and major axis L, whose largest distance from
/// the chord is √(L² − |AB|²)/2 (<see cref="ArcLengthRadius"/>).
/// </summary>
public static class EnvelopeBound
{
    /// <summary>Relative and absolute slack for the integrator's own local error and rounding.</summary>
    public const double RelativeSlack = 1e-3, AbsoluteSlack = 1e-9;

    public static double Radius(Double3 a, Double3 b, double arcLength, double sampledCurvature, CurvatureBoundGrid grid) =>
        Radius(a, b, arcLength, sampledCurvature, grid, out _);

    /// <summary>As <see cref="Radius(Double3, Double3, double, double, CurvatureBoundGrid)"/>; <paramref name="capped"/> says the capsule bound was infinite and the arc-length bound replaced it.</summary>
    public static double Radius(Double3 a, Double3 b, double arcLength, double sampledCurvature, CurvatureBoundGrid grid, out bool capped) =>
        Radius(a, b, arcLength, sampledCurvature, new GridBound(grid), out capped);

    /// <summary>As above, with the curvature bound of any <see cref="ICurvatureBound"/> (the form GPU kernels call).</summary>
    public static double Radius<TBound>(Double3 a, Double3 b, double arcLength, double sampledCurvature, in TBound bound, out bool capped)
        where TBound : struct, ICurvatureBound
    {
        capped = false;
        if (arcLength <= 0) return 0;
        Aabb3 region = Aabb3.FromPoints(a, b).Expanded(0.5 * arcLength);
        double k = System.Math.Max(sampledCurvature, bound.MaxCurvatureIn(region));
        // Vacuum segments are exactly straight: keep their bound exactly 0.
        if (k == 0) return 0;
        double capsule = k * arcLength * arcLength / 8 * (1 + RelativeSlack) + AbsoluteSlack * (1 + arcLength);
        if (double.IsFinite(capsule)) return capsule;
        capped = true;
        return ArcLengthRadius(a, b, arcLength);
    }

    private readonly struct GridBound(CurvatureBoundGrid grid) : ICurvatureBound
    {
        public double MaxCurvatureIn(in Aabb3 region) => grid.MaxCurvatureIn(in region);
    }

    /// <summary>√(L² − |AB|²)/2 with slack: the bound of any path of length L from A to B, whatever its curvature.</summary>
    public static double ArcLengthRadius(Double3 a, Double3 b, double arcLength)
    {
        double chord = (b - a).Length();
        return 0.5 * System.Math.Sqrt(System.Math.Max(0, arcLength * arcLength - chord * chord)) * (1 + RelativeSlack)
            + AbsoluteSlack * (1 + arcLength);
    }
}
