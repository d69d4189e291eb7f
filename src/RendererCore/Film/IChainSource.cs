using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Camera rays' segment chains traced somewhere other than the band renderer (a GPU backend's Pass-1 kernel), handed to
/// <see cref="BandRenderer{TTransport, TStart, TGeometry}.Pass1From"/> so that its own deferred Pass-2 tests and shades them.
/// </summary>
public interface IChainSource<TStart> where TStart : struct
{
    /// <summary>
    /// Appends sample <paramref name="sample"/> of pixel (<paramref name="px"/>, <paramref name="py"/>)'s chain, with each
    /// segment's start state and steps, to <paramref name="buffer"/>, exactly as the renderer's own transport and
    /// <see cref="ChainSink{TStart}"/> would have; <paramref name="result"/> is the transport's result and
    /// <paramref name="weight"/> the sample's filter weight. False where the camera has no ray there.
    /// </summary>
    bool Append(int px, int py, int sample, SegmentChainBuffer<TStart> buffer, out TransportResult result, out double weight);
}
