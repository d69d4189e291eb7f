using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>What one geodesic advance did: the pipeline's <see cref="TransportResult"/> plus the final chart state and both frequency ratios.</summary>
public struct GeodesicResult
{
    /// <summary>
    /// Termination, final scene position/direction/path length, step and segment counts, the universe, and what the
    /// ray ended in. A ray that ends on the <see cref="ThinDisk"/> reports <see cref="TerminationCode.Hit"/> with
    /// <see cref="TransportResult.HitDisk"/> set; its <see cref="TransportResult.FrequencyRatio"/> is the one of the
    /// emitter it ended on (disk, or sky when it escaped).
    /// </summary>
    public TransportResult Transport;
    /// <summary>Final chart state (x^μ, k^μ, λ, max |g(k,k)|/(k^t)² seen).</summary>
    public RayState4 Final;
    /// <summary>
    /// g = ν_obs/ν_emit for the disk's Keplerian emitter at the crossing (NaN when there is none, or its orbit is not
    /// timelike there). ν_obs is measured by the launching observer (the camera tetrad), or at infinity for a bare chart launch.
    /// </summary>
    public double DiskFrequencyRatio;
    /// <summary>g = ν_obs/ν_∞ for a static emitter at infinity (the celestial sphere): ν_obs over E = −p_t.</summary>
    public double InfinityFrequencyRatio;

    /// <summary>Which ℝ³ copy the ray ended in: +1, or −1 on the far side of a wormhole (universe 1).</summary>
    public readonly int Side => Transport.Universe == 0 ? 1 : -1;
    /// <summary>The ray ended on the thin disk (at <see cref="DiskPoint"/>, orbital radius <see cref="DiskRadius"/>).</summary>
    public readonly bool HitDisk => Transport.HitDisk;
    public readonly Double3 DiskPoint => Transport.HitDisk ? Transport.Final.Position : default;
    public readonly double DiskRadius => Transport.DiskRadius;
}
