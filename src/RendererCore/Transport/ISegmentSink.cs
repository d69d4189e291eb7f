namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Consumes a ray's segments as they are produced, so a chain never has to exist in full. Implemented by
/// structs (a chain buffer, an immediate geometry test, a recorder in tests).
/// </summary>
public interface ISegmentSink
{
    /// <summary>Receives the next segment; returns false to stop the ray.</summary>
    bool Accept(in RaySeg segment);
}
