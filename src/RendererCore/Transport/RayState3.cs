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

    public RayState3(Double3 position, Double3 direction, double pathLength = 0)
    {
        Position = position; Direction = direction.Normalized(); PathLength = pathLength;
    }
}
