using System;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Named radial lens profiles giving the absolute index n(ρ) and dn/dρ (ρ the local radius, R the profile radius).
/// </summary>
public static class LensProfiles
{
    /// <summary>Eaton's index is singular at the centre; ρ is clamped to this fraction of R there.</summary>
    public const double EatonCoreFraction = 1e-3;

    /// <summary>n and dn/dρ of a named profile; false if <paramref name="profile"/> is not a lens profile.</summary>
    public static bool TryEval(FieldCurveType profile, double rho, double radius, double n0, out double n, out double dndrho)
    {
        double x = rho / radius;
        switch (profile)
        {
            case FieldCurveType.Luneburg:
            {
                // n = sqrt(2 − x²) inside R; at the rim n = 1 so the lens joins vacuum continuously.
                double arg = Math.Max(2 - x * x, 1e-300);
                n = Math.Sqrt(arg);
                dndrho = -x / (n * radius);
                return true;
            }
            case FieldCurveType.MaxwellFishEye:
            {
                double d = 1 + x * x;
                n = n0 / d;
                dndrho = -2 * n0 * x / (d * d * radius);
                return true;
            }
            case FieldCurveType.Eaton:
            {
                if (x < EatonCoreFraction) { x = EatonCoreFraction; }
                double arg = Math.Max(2 / x - 1, 0);
                n = Math.Sqrt(arg);
                dndrho = rho / radius < EatonCoreFraction || n == 0 ? 0 : -1 / (x * x * n * radius);
                return true;
            }
            default:
                n = 1; dndrho = 0;
                return false;
        }
    }

    /// <summary>
    /// Range of n and the largest |dn/dρ| over ρ ∈ [rho0, rho1] (Luneburg: rho1 ≤ R). Luneburg's n and |n′| are
    /// monotone in ρ; the fish-eye's n is monotone and |n′| ∝ x/(1 + x²)² peaks at x = 1/√3. False for Eaton,
    /// whose |∇n|/n is unbounded at the rim where n → 0.
    /// </summary>
    public static bool Bounds(FieldCurveType profile, double rho0, double rho1, double radius, double n0,
        out double nMin, out double nMax, out double maxSlope)
    {
        nMin = double.PositiveInfinity; nMax = double.NegativeInfinity; maxSlope = 0;
        if (profile is not (FieldCurveType.Luneburg or FieldCurveType.MaxwellFishEye)) return false;
        Include(profile, rho0, radius, n0, ref nMin, ref nMax, ref maxSlope);
        Include(profile, rho1, radius, n0, ref nMin, ref nMax, ref maxSlope);
        double peak = radius / Math.Sqrt(3);
        if (profile == FieldCurveType.MaxwellFishEye && peak > rho0 && peak < rho1)
            Include(profile, peak, radius, n0, ref nMin, ref nMax, ref maxSlope);
        return true;
    }

    private static void Include(FieldCurveType profile, double rho, double radius, double n0,
        ref double nMin, ref double nMax, ref double maxSlope)
    {
        TryEval(profile, rho, radius, n0, out double n, out double dndrho);
        nMin = Math.Min(nMin, n); nMax = Math.Max(nMax, n);
        maxSlope = Math.Max(maxSlope, Math.Abs(dndrho));
    }
}
