using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity;

/// <summary>What one geodesic advance did: the Tier-0 diagnostics plus the final chart state.</summary>
public struct GeodesicResult
{
    /// <summary>Termination, final scene position/direction/path length, step and segment counts.</summary>
    public TransportResult Transport;
    /// <summary>Final chart state (x^μ, k^μ, λ, max |g(k,k)|/(k^t)² seen).</summary>
    public RayState4 Final;
    /// <summary>Which ℝ³ copy the ray ended in (−1: far side of a wormhole).</summary>
    public int Side;
}
