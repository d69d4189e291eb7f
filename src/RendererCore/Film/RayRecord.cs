using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Where a ray's chain lies in its row buffer, and how its transport ended.</summary>
internal struct RayRecord
{
    public int Start, Count;
    public TransportResult Result;
    /// <summary>The sample's reconstruction-filter weight (±1).</summary>
    public double Weight;
}
