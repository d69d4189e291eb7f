using System;

namespace XPrimeRay.RendererCore.Optics;

/// <summary>
/// Fresnel power coefficients at a smooth interface between indices n₁ (incident side) and n₂, for unpolarised light:
/// the average of the s- and p-polarised reflectances, R = (r_s² + r_p²)/2 with
/// r_s = (n₁cos θᵢ − n₂cos θₜ)/(n₁cos θᵢ + n₂cos θₜ) and r_p = (n₂cos θᵢ − n₁cos θₜ)/(n₂cos θᵢ + n₁cos θₜ).
/// Beyond the critical angle (sin θₜ = (n₁/n₂) sin θᵢ &gt; 1) R = 1.
/// </summary>
public static class Fresnel
{
    /// <summary>cos θₜ from cos θᵢ by Snell's law, or NaN under total internal reflection.</summary>
    public static double TransmittedCosine(double n1, double n2, double cosIncident)
    {
        double eta = n1 / n2;
        double sin2t = eta * eta * Math.Max(0, 1 - cosIncident * cosIncident);
        return sin2t >= 1 ? double.NaN : Math.Sqrt(1 - sin2t);
    }

    /// <summary>Unpolarised reflectance for a ray arriving at angle acos(<paramref name="cosIncident"/>) from the normal (cos ≥ 0).</summary>
    public static double Reflectance(double n1, double n2, double cosIncident)
    {
        double ci = Math.Abs(cosIncident);
        double ct = TransmittedCosine(n1, n2, ci);
        if (double.IsNaN(ct)) return 1;
        double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);
        double rp = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct);
        return 0.5 * (rs * rs + rp * rp);
    }

    /// <summary>
    /// Unpolarised transmittance from the amplitude transmission coefficients t_s = 2n₁cos θᵢ/(n₁cos θᵢ + n₂cos θₜ),
    /// t_p = 2n₁cos θᵢ/(n₂cos θᵢ + n₁cos θₜ), weighted by the beam's power ratio n₂cos θₜ/(n₁cos θᵢ) — computed on its
    /// own, not as 1 − R, so that R + T = 1 is a check of the pair. 0 under total internal reflection and at grazing incidence.
    /// </summary>
    public static double Transmittance(double n1, double n2, double cosIncident)
    {
        double ci = Math.Abs(cosIncident);
        double ct = TransmittedCosine(n1, n2, ci);
        if (double.IsNaN(ct) || ci == 0) return 0;
        double ts = 2 * n1 * ci / (n1 * ci + n2 * ct);
        double tp = 2 * n1 * ci / (n2 * ci + n1 * ct);
        return 0.5 * (ts * ts + tp * tp) * (n2 * ct) / (n1 * ci);
    }
}
