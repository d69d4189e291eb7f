using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// One passage of a ray through a wormhole's throat: which wormhole, from and to which universe, the throat point in each
/// universe's coordinates (the same point of the chart's throat sphere, seen from either side), and the path length there.
/// </summary>
public readonly record struct ThroatCrossing(int Wormhole, int FromUniverse, int ToUniverse, Double3 FromPoint, Double3 ToPoint, double PathLength);

/// <summary>Receives a ray's throat crossings in order (a struct, passed by ref: no allocation, no dispatch).</summary>
public interface ICrossingSink
{
    void Crossed(in ThroatCrossing crossing);
}

/// <summary>Discards crossings (rendering).</summary>
public struct NoCrossings : ICrossingSink
{
    public readonly void Crossed(in ThroatCrossing crossing) { }
}
