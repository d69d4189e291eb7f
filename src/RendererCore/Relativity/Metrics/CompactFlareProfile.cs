using System;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// A wormhole whose exterior is exactly flat (compact support): Φ = 0, r = ρ on the cylinder |ℓ| ≤ a, then a flare
/// r = ρ + ∫₀^{|ℓ|−a} s(ξ/w) dξ of width w, with s the quintic smoothstep 10t³ − 15t⁴ + 6t⁵ rising from 0 to 1, so
/// r = ρ + w(5t⁴/2 − 3t⁵ + t⁶) with t = (|ℓ| − a)/w; and for |ℓ| ≥ a + w exactly r = |ℓ| − (a + w/2 − ρ), dr/dℓ = ±1.
/// There the spatial metric is dr² + r²dΩ², plain Euclidean space, so outside the mouth radius
/// <see cref="MouthRadius"/> = ρ + w/2 a ray is a straight line of the scene and the gluing to a universe is exact.
/// r is C³ (s, s′ and s″ vanish at both ends of the flare), so integrators see no kink.
/// </summary>
public readonly struct CompactFlareProfile : IWormholeProfile
{
    public readonly double Rho, HalfLength, FlareWidth;

    /// <param name="rho">Throat radius ρ &gt; 0.</param>
    /// <param name="halfLength">a ≥ 0, half the length of the cylindrical interior.</param>
    /// <param name="flareWidth">w &gt; 0, the proper length over which the flare opens to flat space (the lensing width).</param>
    public CompactFlareProfile(double rho, double halfLength, double flareWidth)
    {
        if (!(rho > 0) || !double.IsFinite(rho)) throw new ArgumentOutOfRangeException(nameof(rho), "ρ must be a finite number > 0");
        if (!(halfLength >= 0) || !double.IsFinite(halfLength)) throw new ArgumentOutOfRangeException(nameof(halfLength), "a must be a finite number ≥ 0");
        if (!(flareWidth > 0) || !double.IsFinite(flareWidth)) throw new ArgumentOutOfRangeException(nameof(flareWidth), "w must be a finite number > 0");
        Rho = rho; HalfLength = halfLength; FlareWidth = flareWidth;
    }

    /// <summary>Areal radius where the exterior becomes exactly flat: ρ + w/2 (the flare's ∫₀¹ s = ½).</summary>
    public double MouthRadius => Rho + 0.5 * FlareWidth;

    /// <summary>Proper length |ℓ| = a + w at which the exterior begins.</summary>
    public double SupportLength => HalfLength + FlareWidth;

    public double Radius(double l, out double drdl)
    {
        double u = Math.Abs(l) - HalfLength;
        if (u <= 0) { drdl = 0; return Rho; }
        if (u >= FlareWidth)
        {
            drdl = l < 0 ? -1 : 1;
            return u - 0.5 * FlareWidth + Rho;
        }
        double t = u / FlareWidth, t2 = t * t, t3 = t2 * t;
        drdl = (l < 0 ? -1 : 1) * t3 * (10 - 15 * t + 6 * t2);
        return Rho + FlareWidth * t2 * t2 * (2.5 - 3 * t + t2);
    }

    /// <summary>
    /// The proper length ℓ ≥ 0 of areal radius <paramref name="r"/> ≥ ρ (the throat, ℓ = 0, for r = ρ): closed form on
    /// the exterior, Newton on the flare's monotone polynomial (safeguarded by its bracket) to the last bits.
    /// </summary>
    public double ProperLength(double r)
    {
        if (!(r >= Rho)) throw new ArgumentOutOfRangeException(nameof(r), $"radius {r} is inside the throat (ρ = {Rho})");
        if (r >= MouthRadius) return r + HalfLength + 0.5 * FlareWidth - Rho;
        if (r == Rho) return 0;
        double target = (r - Rho) / FlareWidth, lo = 0, hi = 1, t = 0.5;
        for (int i = 0; i < 60; i++)
        {
            double t2 = t * t, f = t2 * t2 * (2.5 - 3 * t + t2) - target, df = t2 * t * (10 - 15 * t + 6 * t2);
            if (f == 0) break;
            if (f < 0) lo = t; else hi = t;
            double next = t - f / df;
            if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
            if (next == t) break;
            t = next;
        }
        return HalfLength + FlareWidth * t;
    }

    /// <summary>
    /// r and |r′| grow with |ℓ|, so both peak at the largest |ℓ|. |r″| = 30t²(1 − t)²/w on the flare (0 elsewhere) rises
    /// to 15/(8w) at t = ½ and falls again: its maximum over the interval is there, or at the end nearer to t = ½.
    /// </summary>
    public void RadiusBounds(double lo, double hi, out double radius, out double slope, out double bend)
    {
        double far = Math.Max(Math.Abs(lo), Math.Abs(hi)), near = lo <= 0 && hi >= 0 ? 0 : Math.Min(Math.Abs(lo), Math.Abs(hi));
        radius = Radius(far, out slope);
        slope = Math.Abs(slope);
        double t0 = Math.Clamp((near - HalfLength) / FlareWidth, 0, 1), t1 = Math.Clamp((far - HalfLength) / FlareWidth, 0, 1);
        double t = t0 <= 0.5 && t1 >= 0.5 ? 0.5 : (Math.Abs(t0 - 0.5) < Math.Abs(t1 - 0.5) ? t0 : t1);
        bend = 30 * t * t * (1 - t) * (1 - t) / FlareWidth;
    }

    public double Redshift(double l, out double dphidl)
    {
        dphidl = 0;
        return 0;
    }
}
