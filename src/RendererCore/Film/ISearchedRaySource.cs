using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Camera rays whose Pass-2 ran where they were traced (a GPU kernel testing each segment as it is produced), with the rest
/// handed over as chains: <see cref="BandRenderer{TTransport, TStart, TGeometry}.Pass1FromSearched"/> shades the first kind
/// as they are and runs its own deferred Pass-2 over the second (the rays the source could not search: curved-hit
/// refinement).
/// </summary>
public interface ISearchedRaySource<TStart> : IChainSource<TStart> where TStart : struct
{
    /// <summary>
    /// True where sample <paramref name="sample"/> of pixel (<paramref name="px"/>, <paramref name="py"/>) was searched at the
    /// source: <paramref name="result"/> is the transport's result as the streaming Pass-2 leaves it (stopped at the first
    /// hit), <paramref name="hit"/> what the search found and <paramref name="weight"/> the sample's filter weight. False where
    /// the renderer's own Pass-2 runs over the chain <see cref="IChainSource{TStart}.Append"/> gives.
    /// </summary>
    bool TrySearched(int px, int py, int sample, out TransportResult result, out double weight, out SearchedHit hit);
}
