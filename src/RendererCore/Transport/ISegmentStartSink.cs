namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Receives the ray state at the start of each segment, just before the segment itself reaches the segment sink:
/// what curved-hit refinement needs to re-integrate the true path of one segment (kept beside the chain, never in
/// <see cref="RaySeg"/>).
/// </summary>
public interface ISegmentStartSink
{
    /// <summary>The state (position, unit direction, path length) at the next segment's start A; when several arrive before a segment, the last one is its start.</summary>
    void SegmentStart(in RayState3 state);
}

/// <summary>Discards start states: the plain <see cref="IRayTransport.Advance{TSink}"/>.</summary>
public struct NoSegmentStarts : ISegmentStartSink
{
    public readonly void SegmentStart(in RayState3 state) { }
}
