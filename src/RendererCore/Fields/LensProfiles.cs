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
}
