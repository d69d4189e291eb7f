using System.Collections.Generic;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Wormholes;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// Traces one ray through a scene with an atlas of universes: geometry as the renderer tests it (each segment against
/// its own universe's), and the sequence of throats it passed. Always per ray: throat compositing is a render preview.
/// </summary>
internal static class AtlasTracer
{
    public static TraceReport Trace(SceneSnapshot snapshot, RayState3 start)
    {
        WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>> transport = AtlasTransportSelector.Build(snapshot, allowCompositing: false);
        var policy = RefinePolicy.Of(snapshot, transport.CanRetrace);
        var segments = new List<RaySeg>();
        var sink = new RefinedFirstHitSink<WormholeAtlasTransport<CompactFlareProfile, DormandPrince5<RayState4>>, AtlasSegmentStart, AtlasGeometryQueryProvider, SegmentListSink>(
            new(transport, new AtlasGeometryQueryProvider(snapshot), policy, policy.SingleRay), new SegmentListSink(segments));
        var log = new CrossingList { Crossings = [] };
        AtlasResult result = transport.Trace(start, transport.StartUniverse, ref sink, ref log, ref sink);
        bool hit = sink.Search.Hit;
        int hitUniverse = sink.Search.HitUniverse;
        SceneSnapshot hitScene = snapshot.Atlas!.Universe(snapshot, hitUniverse);
        return new TraceReport(result.Transport, hit ? TerminationCode.Hit : result.Transport.Termination, segments,
            hit ? sink.Search.HitInfo : null, hit ? hitScene.Geometry.Paths[sink.Search.HitInfo.InstanceIndex] : null,
            hit ? sink.Search.PathToHit : result.Transport.Final.PathLength, "DOPRI5 (inside mouths)", snapshot.Atlas.Desc.Tolerance)
        {
            Atlas = new AtlasTraceInfo(transport.StartUniverse, hit ? hitUniverse : result.Transport.Universe, log.Crossings, result.MouthVisits),
        };
    }

    private struct CrossingList : ICrossingSink
    {
        public List<ThroatCrossing> Crossings;
        public readonly void Crossed(in ThroatCrossing crossing) => Crossings.Add(crossing);
    }
}
