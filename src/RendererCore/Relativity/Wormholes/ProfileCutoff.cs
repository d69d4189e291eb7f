using System;
using XPrimeRay.RendererCore.Relativity.Metrics;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// What gluing a wormhole to flat space at a cut-off radius costs: a mouth treats everything beyond its radius R as
/// Euclidean, which is exact for a compact-support profile (<see cref="CompactFlareProfile"/>) and an approximation for the
/// asymptotically flat ones (Ellis, Interstellar), whose tails still bend light.
/// </summary>
/// <remarks>
/// With Φ = 0, a null ray of impact parameter b sweeps dφ/dℓ = b/(r√(r² − b²)); flat space sweeps the same with dℓ = dr.
/// So the azimuth the cut-off loses on one leg (from R to infinity) is
/// δ(b, R) = ∫_{ℓ_R}^∞ b(1 − |r′|)/(r√(r² − b²)) dℓ ≥ 0, and a ray that comes in from far away and leaves again (on either
/// side) loses 2δ: the deflection error of the glued mouth. Leading orders: Ellis (throat a) 1 − r′ ≈ a²/(2ℓ²), so
/// 2δ ≈ b a²/(3R³); Interstellar 1 − r′ ≈ M/ℓ, so 2δ ≈ bM/R². The quadrature maps ℓ = ℓ_R/u, u ∈ (0, 1], which turns the
/// algebraic tail into an integrand analytic in u (it vanishes at u = 0), and uses composite Gauss–Legendre.
/// </remarks>
public static class ProfileCutoff
{
    /// <summary>
    /// δ(b, R): the azimuth one leg of a ray of impact parameter <paramref name="b"/> &lt; <paramref name="cutoffRadius"/>
    /// sweeps beyond areal radius R in the wormhole, less what it sweeps in flat space (radians, ≥ 0; exactly 0 where the
    /// profile is flat beyond R).
    /// </summary>
    /// <exception cref="ArgumentOutOfRangeException">b ≥ R, or R at or inside the throat.</exception>
    public static double TailSweep<TProfile>(in TProfile profile, double b, double cutoffRadius) where TProfile : struct, IWormholeProfile
    {
        if (!(b >= 0 && b < cutoffRadius))
            throw new ArgumentOutOfRangeException(nameof(b), $"impact parameter {b} must be in [0, R = {cutoffRadius}): a ray with b ≥ R never reaches the cut-off sphere");
        double lR = ProperLengthAt(in profile, cutoffRadius);
        double sum = 0;
        for (int panel = 0; panel < Panels; panel++)
        {
            double u0 = (double)panel / Panels, u1 = (double)(panel + 1) / Panels, half = 0.5 * (u1 - u0), mid = 0.5 * (u0 + u1);
            for (int i = 0; i < GaussNodes.Length; i++)
            {
                double u = mid + half * GaussNodes[i], l = lR / u;
                double r = profile.Radius(l, out double slope);
                sum += half * GaussWeights[i] * b * (1 - Math.Abs(slope)) / (r * Math.Sqrt((r - b) * (r + b))) * lR / (u * u);
            }
        }
        return sum;
    }

    /// <summary>The smallest ℓ ≥ 0 with r(ℓ) ≥ <paramref name="r"/>, by bisection on the non-decreasing r(|ℓ|) (to the last bit).</summary>
    /// <exception cref="ArgumentOutOfRangeException">r is below the throat radius r(0).</exception>
    public static double ProperLengthAt<TProfile>(in TProfile profile, double r) where TProfile : struct, IWormholeProfile
    {
        double throat = profile.Radius(0, out _);
        if (!(r >= throat)) throw new ArgumentOutOfRangeException(nameof(r), $"radius {r} is inside the wormhole's throat (radius {throat})");
        if (r == throat) return 0;
        double lo = 0, hi = Math.Max(1, r);
        while (profile.Radius(hi, out _) < r) hi *= 2;
        while (true)
        {
            double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) return hi;
            if (profile.Radius(mid, out _) < r) lo = mid; else hi = mid;
        }
    }

    /// <summary>
    /// Panels × nodes: 8 × 16 Gauss–Legendre points. Measured against the Ellis closed form (elliptic integrals) the
    /// rule is at rounding (≤ 1e-15 relative) for R ≥ 2a; doubling the panels changes no printed digit.
    /// </summary>
    private const int Panels = 8;

    private static readonly double[] GaussNodes = new double[16], GaussWeights = new double[16];

    static ProfileCutoff() => GaussLegendreRule.Fill(GaussNodes, GaussWeights);
}
