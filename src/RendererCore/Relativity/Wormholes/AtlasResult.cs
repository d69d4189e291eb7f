using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>What one ray did in a <see cref="WormholeSceneGraph{TProfile}"/>: the pipeline's result plus how often it met a mouth and passed a throat.</summary>
public struct AtlasResult
{
    /// <summary>Termination, final world state and path length, steps and segments, and the universe it ended in.</summary>
    public TransportResult Transport;
    /// <summary>Throats passed (each wormhole passage counts once).</summary>
    public int Crossings;
    /// <summary>Mouth balls entered (a ray that only skirts a mouth enters its ball and leaves it again on the same side).</summary>
    public int MouthVisits;
}
