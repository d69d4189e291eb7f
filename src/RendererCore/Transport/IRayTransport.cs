namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Advances one ray through a transport model and streams its RaySeg chain into a sink (charter §13.1).
/// Implemented by structs and used through generic parameters, so the per-step loop is specialised per
/// transport, integrator and sink.
/// </summary>
public interface IRayTransport
{
    TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink;

    /// <summary>As <see cref="Advance{TSink}"/>, also handing <paramref name="starts"/> each segment's start state before the segment.</summary>
    TransportResult Advance<TSink, TStarts>(RayState3 start, ref TSink sink, ref TStarts starts)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink;

    /// <summary>Whether <see cref="Retrace{TSink}"/> re-integrates the true path (false: refinement is not available).</summary>
    bool CanRetrace { get; }

    /// <summary>
    /// Re-integrates the path from <paramref name="from"/> (a state reported to an <see cref="ISegmentStartSink"/>) over
    /// <paramref name="arcLength"/> with the same field and integrator, emitting pieces of at most
    /// <paramref name="maxPieceLength"/> arc length, each with its own RadiusBound, and each piece's start state before it.
    /// </summary>
    TransportResult Retrace<TSink>(RayState3 from, double arcLength, double maxPieceLength, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink;
}
