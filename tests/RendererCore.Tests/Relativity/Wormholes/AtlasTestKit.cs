using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Tests.Relativity.Wormholes;

/// <summary>Builders and recorders shared by the wormhole-atlas tests.</summary>
internal static class AtlasTestKit
{
    public static readonly CompactFlareProfile Flare = new(1, 0.4, 1.5);

    public static WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> Transport(
        WormholeSceneGraph<CompactFlareProfile> graph, double tolerance = 1e-12, int budget = 16, int startUniverse = 0) =>
        new(graph, new GeodesicSettings(tolerance, maxStep: 1e3, maxSteps: 100_000), startUniverse, budget, 1e4);

    public static WormholeSceneGraph<CompactFlareProfile> TwoUniverses(MouthPlacement a, MouthPlacement b) =>
        new(2, [new WormholeChart<CompactFlareProfile>(Flare, double.NaN, a, b)]);

    public struct Recorder : ISegmentSink
    {
        public List<RaySeg> Segments;
        public bool Accept(in RaySeg segment) { Segments.Add(segment); return true; }
    }

    public struct CrossingLog : ICrossingSink
    {
        public List<ThroatCrossing> Crossings;
        public void Crossed(in ThroatCrossing crossing) => Crossings.Add(crossing);
    }

    public static AtlasResult Trace(in WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> transport, Double3 origin, Double3 direction,
        out List<RaySeg> segments, out List<ThroatCrossing> crossings, int universe = 0)
    {
        var sink = new Recorder { Segments = [] };
        var log = new CrossingLog { Crossings = [] };
        AtlasResult r = transport.Trace(new RayState3(origin, direction), universe, ref sink, ref log);
        segments = sink.Segments;
        crossings = log.Crossings;
        return r;
    }
}
