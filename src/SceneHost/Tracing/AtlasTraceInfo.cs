using System.Collections.Generic;
using XPrimeRay.RendererCore.Relativity.Wormholes;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// Where a traced ray went in a scene of several universes: where it started and ended (or hit), the throats it passed in
/// order with their points in both universes, and how many mouth balls it entered.
/// </summary>
public sealed record AtlasTraceInfo(int StartUniverse, int FinalUniverse, IReadOnlyList<ThroatCrossing> Crossings, int MouthVisits);
