using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Geometry.Mesh;

/// <summary>
/// <see cref="StraightRayHits"/> against the path it short-cuts: the scene's own GRIN transport driving a
/// <see cref="RefinedFirstHitSink{TTransport, TStart, TGeometry, TInner}"/> over the two-level BVH. The oracle is that
/// path run on the same ray; both must agree bit for bit (no tolerance: the short cut claims the same arithmetic).
/// </summary>
public sealed class StraightRayHitsTests
{
    [Fact]
    public void StraightFlightsGiveTheTransportsResultAndHitOnRandomScenes()
    {
        var rng = new Random(19);
        int[] counts = new int[2];
        for (int scene = 0; scene < 6; scene++)
        {
            SceneSnapshot snapshot = SnapshotBuilder.Build(MeshSceneFactory.RandomScene(rng, 2 + rng.Next(4), 1 + rng.Next(3)));
            TransportSelector.Run(snapshot, new Compare(snapshot, new Random(rng.Next()), counts));
        }
        // Both outcomes must be exercised: rays that hit and rays that escape.
        Assert.True(counts[0] > 200 && counts[1] > 200, $"{counts[0]} hits, {counts[1]} escapes");
    }

    [Fact]
    public void NoStraightFlightWhereAFieldIsBound()
    {
        var scene = new SceneDescription
        {
            Fields = [new FieldSourceDesc { Path = "fields/slab", Shape = XPrimeRay.RendererCore.Fields.FieldShapeType.BoxVolume, A = 1, B = 0, Amplitude = 0.5 }],
            Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere }],
        };
        bool[] straight = [true];
        TransportSelector.Run(SnapshotBuilder.Build(scene), new Probe(straight));
        Assert.False(straight[0]);
    }

    private readonly struct Probe(bool[] straight) : ITransportConsumer
    {
        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct =>
            straight[0] = transport is IStraightFlightTransport t && t.TryStraightFlight(out _);
    }

    private readonly struct Compare(SceneSnapshot snapshot, Random rng, int[] counts) : ITransportConsumer
    {
        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            Assert.True(transport is IStraightFlightTransport t && t.TryStraightFlight(out _), "a scene without fields flies straight");
            ((IStraightFlightTransport)transport).TryStraightFlight(out StraightFlight flight);
            var geometry = new BVHGeometryQueryProvider(snapshot);
            var policy = RefinePolicy.Of(snapshot, transport.CanRetrace);
            RefineTally tally = policy.SingleRay;
            // One search restarted for every ray, as a row shares it.
            var shared = new RayHitSearch<TTransport, TStart, BVHGeometryQueryProvider>(transport, geometry, policy, tally);
            for (int k = 0; k < 300; k++)
            {
                Double3 from = MeshSceneFactory.RandomPoint(rng, 5);
                var start = new RayState3(from, MeshSceneFactory.RandomPoint(rng, 1) - from * (k % 2), rng.NextDouble());
                int cap = k % 50 == 0 ? 1 : 256;
                var sink = new RefinedFirstHitSink<TTransport, TStart, BVHGeometryQueryProvider, Cap>(
                    new RayHitSearch<TTransport, TStart, BVHGeometryQueryProvider>(transport, geometry, policy, tally), new Cap(cap));
                TransportResult expected = transport.Advance(start, ref sink, ref sink);
                shared.Restart(in tally);
                TransportResult actual = StraightRayHits.Trace(in flight, in start, cap, ref shared);

                Assert.Equal((expected.Termination, expected.Steps, expected.Segments, expected.InterfaceLoss, expected.Universe),
                    (actual.Termination, actual.Steps, actual.Segments, actual.InterfaceLoss, actual.Universe));
                Assert.Equal((expected.Final.Position, expected.Final.Direction, expected.Final.PathLength),
                    (actual.Final.Position, actual.Final.Direction, actual.Final.PathLength));
                ref var e = ref sink.Search;
                Assert.Equal((e.Hit, e.PathToHit, e.HitSegment, e.HitSteps, e.HitUniverse, e.Candidates),
                    (shared.Hit, shared.PathToHit, shared.HitSegment, shared.HitSteps, shared.HitUniverse, shared.Candidates));
                Assert.Equal((e.HitInfo.InstanceIndex, e.HitInfo.PrimitiveId, e.HitInfo.T, e.HitInfo.U, e.HitInfo.V, e.HitInfo.Position, e.HitInfo.Normal),
                    (shared.HitInfo.InstanceIndex, shared.HitInfo.PrimitiveId, shared.HitInfo.T, shared.HitInfo.U, shared.HitInfo.V, shared.HitInfo.Position, shared.HitInfo.Normal));
                Assert.Equal((e.HitDirection, e.HitPieceStart), (shared.HitDirection, shared.HitPieceStart));
                Assert.Equal((e.Tally.Refined, e.Tally.Fallbacks), (shared.Tally.Refined, shared.Tally.Fallbacks));

                // The shadow-ray form: whether the ray meets a surface, with the same broadphase count.
                bool meets = StraightRayHits.Meets(in flight, in start, in geometry, in policy, out int candidates);
                Assert.Equal((e.Hit, e.Candidates), (meets, (long)candidates));
                counts[e.Hit ? 0 : 1]++;
            }
        }
    }

    private struct Cap(int cap) : ISegmentSink
    {
        private int _count;
        public bool Accept(in RaySeg segment) => ++_count < cap;
    }
}
