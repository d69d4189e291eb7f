using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>What a chain kernel writes per ray (blittable), and the CPU result type it stands for.</summary>
public interface IChainOutcome
{
    /// <summary>Segments the ray emitted (all of them, also those its slots had no room for).</summary>
    int SegmentCount { get; }

    TransportResult ToTransportResult();
}
