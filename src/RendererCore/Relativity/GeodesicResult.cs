using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity;

/// <summary>What one geodesic advance did: the Tier-0 diagnostics plus the final chart state and any disk emission.</summary>
public struct GeodesicResult
{
    /// <summary>
    /// Termination, final scene position/direction/path length, step and segment counts. A ray that ends on
    /// the <see cref="ThinDisk"/> reports <see cref="TerminationCode.Hit"/> with <see cref="HitDisk"/> set.
    /// </summary>
    public TransportResult Transport;
    /// <summary>Final chart state (x^μ, k^μ, λ, max |g(k,k)|/(k^t)² seen).</summary>
    public RayState4 Final;
    /// <summary>Which ℝ³ copy the ray ended in (−1: far side of a wormhole).</summary>
    public int Side;
    /// <summary>The ray ended on the thin disk (at <see cref="DiskPoint"/>, orbital radius <see cref="DiskRadius"/>).</summary>
    public bool HitDisk;
    public Double3 DiskPoint;
    public double DiskRadius;
    /// <summary>
    /// g = ν_obs/ν_emit for the disk's Keplerian emitter (NaN when its orbit is not timelike there).
    /// ν_obs is measured by the launching observer (the camera tetrad), or at infinity for a bare chart launch.
    /// </summary>
    public double DiskFrequencyRatio;
    /// <summary>g = ν_obs/ν_∞ for a static emitter at infinity (the celestial sphere): ν_obs over E = −p_t.</summary>
    public double InfinityFrequencyRatio;
}
