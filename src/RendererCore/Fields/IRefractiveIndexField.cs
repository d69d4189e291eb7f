using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>A scalar refractive index n(x) with its exact gradient, in world space.</summary>
public interface IRefractiveIndexField
{
    /// <summary>n at <paramref name="p"/>; <paramref name="gradient"/> receives ∇n there.</summary>
    double IndexAt(Double3 p, out Double3 gradient);
}
