using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// The wormhole of James, von Tunzelmann, Franklin &amp; Thorne, Am. J. Phys. 83, 486 (2015), their eq. (5):
/// Φ = 0, r = ρ inside the cylinder |ℓ| ≤ a, and outside r = ρ + M(x·atan x − ½ln(1 + x²)) with
/// x = 2(|ℓ| − a)/(πM). ρ is the throat radius, 2a the cylinder's length, M sets the lensing width
/// (far away the outside looks like a mass M). dr/dℓ = sign(ℓ)(2/π)atan x is continuous; r'' jumps at |ℓ| = a
/// (as in the paper), so integrators should not step across that kink with huge steps.
/// </summary>
public readonly struct InterstellarProfile : IWormholeProfile
{
    public readonly double Rho, HalfLength, LensingMass;

    /// <param name="rho">Throat radius ρ &gt; 0.</param>
    /// <param name="halfLength">a ≥ 0, half the length of the cylindrical interior.</param>
    /// <param name="lensingMass">M &gt; 0.</param>
    public InterstellarProfile(double rho, double halfLength, double lensingMass)
    {
        if (!(rho > 0)) throw new ArgumentOutOfRangeException(nameof(rho), "ρ must be > 0");
        if (!(halfLength >= 0)) throw new ArgumentOutOfRangeException(nameof(halfLength), "a must be ≥ 0");
        if (!(lensingMass > 0)) throw new ArgumentOutOfRangeException(nameof(lensingMass), "M must be > 0");
        Rho = rho; HalfLength = halfLength; LensingMass = lensingMass;
    }

    public double Radius(double l, out double drdl)
    {
        double outside = Math.Abs(l) - HalfLength;
        if (outside <= 0)
        {
            drdl = 0;
            return Rho;
        }
        double x = 2 * outside / (Math.PI * LensingMass);
        double atan = Math.Atan(x);
        drdl = ScalarMath.Sign(l) * (2 / Math.PI) * atan;
        return Rho + LensingMass * (x * atan - 0.5 * Math.Log(1 + x * x));
    }

    /// <summary>
    /// r and |r′| = (2/π)·atan x grow with |ℓ|, so both peak at the largest |ℓ|. r″ is 0 inside the cylinder and
    /// 4/(π²M(1 + x²)) outside, falling with |ℓ|: it peaks at the smallest |ℓ| ≥ a in the interval (its limit
    /// 4/(π²M) from outside when the interval reaches the kink).
    /// </summary>
    public void RadiusBounds(double lo, double hi, out double radius, out double slope, out double bend)
    {
        double far = Math.Max(Math.Abs(lo), Math.Abs(hi)), near = lo <= 0 && hi >= 0 ? 0 : Math.Min(Math.Abs(lo), Math.Abs(hi));
        radius = Radius(far, out slope);
        slope = Math.Abs(slope);
        if (far <= HalfLength) { bend = 0; return; }
        double x = 2 * Math.Max(near - HalfLength, 0) / (Math.PI * LensingMass);
        bend = 4 / (Math.PI * Math.PI * LensingMass * (1 + x * x));
    }

    public double Redshift(double l, out double dphidl)
    {
        dphidl = 0;
        return 0;
    }
}
