using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>Ray state for Tiers 0–1 (charter §13.1): position, unit direction and path length so far.</summary>
public struct RayState3
{
    public Double3 Position;
    /// <summary>Unit tangent dx/ds.</summary>
    public Double3 Direction;
    /// <summary>Arc length travelled from the ray origin.</summary>
    public double PathLength;
    /// <summary>
    /// Power fraction lost to unfollowed branches at index jumps before this state (see
    /// <see cref="TransportResult.InterfaceLoss"/>): the GRIN transport's segment start states carry it so that a
    /// buffered chain knows the loss up to any of its segments. 0 for a ray's own start.
    /// </summary>
    public double InterfaceLoss;

    public RayState3(Double3 position, Double3 direction, double pathLength = 0)
    {
        Position = position; Direction = direction.Normalized(); PathLength = pathLength;
    }
}
