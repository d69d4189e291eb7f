namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Rays for <see cref="GrinLaneTransport"/>, which integrates several at once, one per lane: the feed hands a lane its
/// next ray, takes each lane's segments (with their start states, as an <see cref="ISegmentStartSink{TStart}"/> and
/// <see cref="ISegmentSink"/> pair would) and its result. Lanes finish in any order; each lane's calls come in the order
/// <see cref="GrinTransport.Advance{TField, TIntegrator, TSink, TStarts, TVolumes}"/> makes them for that ray.
/// </summary>
public interface IGrinRayFeed
{
    /// <summary>The next ray for <paramref name="lane"/>; false when there are no more.</summary>
    bool TryNext(int lane, out RayState3 ray);

    /// <summary>The start state of the segment <paramref name="lane"/> emits next (<see cref="ISegmentStartSink{TStart}.SegmentStart"/>).</summary>
    void SegmentStart(int lane, in RayState3 start, int steps);

    /// <summary>A segment of <paramref name="lane"/>'s ray; false stops that ray (<see cref="ISegmentSink.Accept"/>).</summary>
    bool Accept(int lane, in RaySeg segment);

    /// <summary><paramref name="lane"/>'s ray has ended with <paramref name="result"/>.</summary>
    void Finished(int lane, in TransportResult result);
}
