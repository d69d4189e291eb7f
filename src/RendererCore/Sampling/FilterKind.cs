using XPrimeRay.RendererCore.Sampling;

namespace XPrimeRay.RendererCore.Sampling;

/// <summary>Reconstruction filters of a pixel's samples (scene key <c>camera.filter.type</c>).</summary>
public enum FilterKind
{
    /// <summary>Uniform over the pixel's own square (radius ½): the plain per-pixel mean.</summary>
    Box,
    /// <summary>Gaussian of σ = radius/3, shifted to reach 0 at the radius: soft, no ringing.</summary>
    Gaussian,
    /// <summary>Mitchell–Netravali cubic with B = C = ⅓: sharper than a Gaussian, small negative lobes.</summary>
    Mitchell,
}
