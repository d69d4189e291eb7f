using System;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Optics;

/// <summary>
/// Directions at a smooth interface between indices n₁ (the side the ray arrives from) and n₂: Snell's law
/// n₁ sin θᵢ = n₂ sin θₜ in the plane of incidence, and the mirror reflection, with the unpolarised Fresnel weights.
/// </summary>
public static class Interface
{
    /// <summary>The mirror image of unit <paramref name="d"/> in the plane with unit normal <paramref name="normal"/> (either orientation).</summary>
    public static Double3 Reflect(Double3 d, Double3 normal) => d - 2 * Double3.Dot(d, normal) * normal;

    /// <summary>
    /// Refracts unit <paramref name="d"/> through the interface with unit normal <paramref name="normal"/> (either
    /// orientation). False under total internal reflection (<paramref name="refracted"/> is then the reflection).
    /// </summary>
    public static bool Refract(Double3 d, Double3 normal, double n1, double n2, out Double3 refracted)
    {
        // Orient the normal against the incoming ray, so cos θᵢ ≥ 0.
        double cosI = -Double3.Dot(d, normal);
        Double3 m = normal;
        if (cosI < 0) { cosI = -cosI; m = -normal; }
        double cosT = Fresnel.TransmittedCosine(n1, n2, cosI);
        if (double.IsNaN(cosT)) { refracted = Reflect(d, normal); return false; }
        double eta = n1 / n2;
        // Tangential part scales by η (Snell); the normal part is −cos θₜ along m.
        refracted = (eta * d + (eta * cosI - cosT) * m).Normalized();
        return true;
    }

    /// <summary>
    /// The branch a single ray follows at an interface: the refracted ray with weight T = 1 − R where one exists, the
    /// reflected ray with weight 1 under total internal reflection. <paramref name="otherWeight"/> is the weight left on
    /// the branch not followed (R, or 0 under total internal reflection).
    /// </summary>
    public static InterfaceEvent FollowTransmitted(Double3 d, Double3 normal, double n1, double n2, out Double3 outgoing,
        out double weight, out double otherWeight)
    {
        if (!Refract(d, normal, n1, n2, out outgoing))
        {
            weight = 1; otherWeight = 0;
            return InterfaceEvent.TotalInternalReflection;
        }
        double r = Fresnel.Reflectance(n1, n2, Math.Abs(Double3.Dot(d, normal)));
        weight = 1 - r; otherWeight = r;
        return InterfaceEvent.Refract;
    }
}
