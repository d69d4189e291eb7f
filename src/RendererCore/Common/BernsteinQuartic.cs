using System;
using System.Runtime.CompilerServices;

namespace XPrimeRay.RendererCore.Common;

/// <summary>
/// A polynomial space curve of degree ≤ 4 on u ∈ [0, 1] in Bernstein form, p(u) = Σᵢ C(4, i) uⁱ(1 − u)⁴⁻ⁱ Pᵢ.
/// Its Bernstein weights are non-negative and sum to 1, so p(u) is a convex combination of P0…P4 (the convex-hull
/// property); p(0) = P0, p(1) = P4; p′ and p″ have control points 4ΔPᵢ and 12Δ²Pᵢ, so the same holds for them.
/// </summary>
public readonly struct BernsteinQuartic
{
    public readonly Double3 P0, P1, P2, P3, P4;

    public BernsteinQuartic(Double3 p0, Double3 p1, Double3 p2, Double3 p3, Double3 p4)
    {
        P0 = p0; P1 = p1; P2 = p2; P3 = p3; P4 = p4;
    }

    /// <summary>
    /// The unique curve of degree ≤ 4 through v0…v4 at u = 0, ¼, ½, ¾, 1: the inverse of the 5×5 Bernstein
    /// collocation matrix, applied to the differences vᵢ − v0 (so rounding scales with the curve's extent, not with
    /// its distance from the origin). Exact, to rounding, for any sampled polynomial of degree ≤ 4.
    /// </summary>
    public static BernsteinQuartic FromQuarterSamples(Double3 v0, Double3 v1, Double3 v2, Double3 v3, Double3 v4)
    {
        Double3 d1 = v1 - v0, d2 = v2 - v0, d3 = v3 - v0, d4 = v4 - v0;
        Double3 p1 = d1 * 4 - d2 * 3 + d3 * (4.0 / 3) - d4 * 0.25;
        Double3 p2 = (d2 * 60 - (d1 + d3) * 32 + d4 * 6.5) * (1.0 / 9);
        Double3 p3 = d1 * (4.0 / 3) - d2 * 3 + d3 * 4 - d4 * (13.0 / 12);
        return new BernsteinQuartic(v0, v0 + p1, v0 + p2, v0 + p3, v4);
    }

    /// <summary>
    /// <see cref="HullDistanceToSegment"/> of the quartic through v0…v4 (at u = 0, ¼, ½, ¾, 1) from its own chord
    /// v0–v4, without forming the curve: only P1…P3 can be off the chord, and they are taken relative to v0.
    /// </summary>
    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    public static double ChordDeviationBound(Double3 v0, Double3 v1, Double3 v2, Double3 v3, Double3 v4)
    {
        Double3 d1 = v1 - v0, d2 = v2 - v0, d3 = v3 - v0, d4 = v4 - v0;
        double len2 = Double3.Dot(d4, d4), inv = len2 > 0 ? 1 / len2 : 0;
        double d = DistanceSquared(d1 * 4 - d2 * 3 + d3 * (4.0 / 3) - d4 * 0.25, d4, inv);
        d = Math.Max(d, DistanceSquared((d2 * 60 - (d1 + d3) * 32 + d4 * 6.5) * (1.0 / 9), d4, inv));
        return Math.Sqrt(Math.Max(d, DistanceSquared(d1 * (4.0 / 3) - d2 * 3 + d3 * 4 - d4 * (13.0 / 12), d4, inv)));
    }

    /// <summary>
    /// The quartic with value <paramref name="p0"/>, first derivative <paramref name="d0"/> and second derivative
    /// <paramref name="dd0"/> at u = 0, and value <paramref name="p1"/> and first derivative <paramref name="d1"/> at
    /// u = 1 (p′(0) = 4(P1 − P0), p″(0) = 12(P2 − 2P1 + P0), p′(1) = 4(P4 − P3)).
    /// </summary>
    public static BernsteinQuartic FromHermite(Double3 p0, Double3 d0, Double3 dd0, Double3 p1, Double3 d1) =>
        new(p0, p0 + d0 * 0.25, p0 + d0 * 0.5 + dd0 * (1.0 / 12), p1 - d1 * 0.25, p1);

    /// <summary>p(u) by de Casteljau's algorithm.</summary>
    public Double3 Evaluate(double u)
    {
        Double3 a = Double3.Lerp(P0, P1, u), b = Double3.Lerp(P1, P2, u), c = Double3.Lerp(P2, P3, u), d = Double3.Lerp(P3, P4, u);
        a = Double3.Lerp(a, b, u); b = Double3.Lerp(b, c, u); c = Double3.Lerp(c, d, u);
        a = Double3.Lerp(a, b, u); b = Double3.Lerp(b, c, u);
        return Double3.Lerp(a, b, u);
    }

    /// <summary>The same curve on u ∈ [0, t], re-parameterised to [0, 1] (the left polygon of de Casteljau's scheme).</summary>
    public BernsteinQuartic Left(double t)
    {
        Double3 a = Double3.Lerp(P0, P1, t), b = Double3.Lerp(P1, P2, t), c = Double3.Lerp(P2, P3, t), d = Double3.Lerp(P3, P4, t);
        Double3 ab = Double3.Lerp(a, b, t), bc = Double3.Lerp(b, c, t), cd = Double3.Lerp(c, d, t);
        Double3 abc = Double3.Lerp(ab, bc, t), bcd = Double3.Lerp(bc, cd, t);
        return new BernsteinQuartic(P0, a, ab, abc, Double3.Lerp(abc, bcd, t));
    }

    /// <summary>
    /// The largest distance of a control point from the segment a–b, an upper bound of every curve point's distance
    /// from it: the distance to a convex set is a convex function, and p(u) is a convex combination of the Pᵢ.
    /// </summary>
    public double HullDistanceToSegment(Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double len2 = Double3.Dot(ab, ab), inv = len2 > 0 ? 1 / len2 : 0;
        double d = Math.Max(DistanceSquared(P0 - a, ab, inv), DistanceSquared(P1 - a, ab, inv));
        d = Math.Max(d, Math.Max(DistanceSquared(P2 - a, ab, inv), DistanceSquared(P3 - a, ab, inv)));
        return Math.Sqrt(Math.Max(d, DistanceSquared(P4 - a, ab, inv)));
    }

    [MethodImpl(MethodImplOptions.AggressiveInlining)]
    private static double DistanceSquared(Double3 fromA, Double3 ab, double invLength2)
    {
        double t = ScalarMath.Clamp(Double3.Dot(fromA, ab) * invLength2, 0, 1);
        return (fromA - ab * t).LengthSquared();
    }

    /// <summary>Componentwise minimum of the control points: a lower bound of p over [0, 1].</summary>
    public Double3 Min() => Double3.Min(Double3.Min(Double3.Min(P0, P1), Double3.Min(P2, P3)), P4);

    /// <summary>Componentwise maximum of the control points: an upper bound of p over [0, 1].</summary>
    public Double3 Max() => Double3.Max(Double3.Max(Double3.Max(P0, P1), Double3.Max(P2, P3)), P4);

    /// <summary>Componentwise sup of |p′| over [0, 1]: the largest |control point| of p′ = Σ 4(Pᵢ₊₁ − Pᵢ)·B³ᵢ.</summary>
    public Double3 MaxAbsFirstDerivative() =>
        Double3.Max(Double3.Max(Double3.Abs(P1 - P0), Double3.Abs(P2 - P1)), Double3.Max(Double3.Abs(P3 - P2), Double3.Abs(P4 - P3))) * 4;

    /// <summary>Componentwise sup of |p″| over [0, 1]: the largest |control point| of p″ = Σ 12(Pᵢ₊₂ − 2Pᵢ₊₁ + Pᵢ)·B²ᵢ.</summary>
    public Double3 MaxAbsSecondDerivative() =>
        Double3.Max(Double3.Max(Double3.Abs(SecondDifference(P0, P1, P2)), Double3.Abs(SecondDifference(P1, P2, P3))),
            Double3.Abs(SecondDifference(P2, P3, P4))) * 12;

    /// <summary>sup |p″| over [0, 1] in the Euclidean norm: the longest control point of p″ (convex hull again).</summary>
    public double MaxSecondDerivativeLength() =>
        12 * Math.Sqrt(Math.Max(SecondDifference(P0, P1, P2).LengthSquared(),
            Math.Max(SecondDifference(P1, P2, P3).LengthSquared(), SecondDifference(P2, P3, P4).LengthSquared())));

    private static Double3 SecondDifference(Double3 a, Double3 b, Double3 c) => a - b * 2 + c;
}
