namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Advances one ray through a transport model and streams its RaySeg chain into a sink (charter §13.1).
/// Implemented by structs and used through generic parameters, so the per-step loop is specialised per
/// transport, integrator and sink.
/// </summary>
public interface IRayTransport
{
    TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink;
}
