using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>
/// The bundle neighbours a GRIN lane row traced are replayed, not traced again: a ray whose start matches a stored
/// neighbour's bits gets that chain (up to where its sink stops it) and never reaches the transport; any other ray, and a
/// neighbour whose chain the segment cap cut, goes through the transport (a counting stand-in).
/// </summary>
public class BundleReplayTests
{
    private static readonly RaySeg First = new(new Double3(0, 0, 0), new Double3(0, 0, -1), 1, 0), Second = new(new Double3(0, 0, -1), new Double3(0, 0.1, -2), 2.01, 1e-3);

    [Fact]
    public void StoredNeighboursAreReplayedAndOthersTraced()
    {
        var row = new GrinLaneRowScratch();
        row.Ensure(1);
        var neighbour = new RayState3(new Double3(0.25, 0, 0), new Double3(0, 0, -1));
        row.BundleStarts[1] = neighbour;
        row.Bundle.Add(in First, default, 1);
        row.Bundle.Add(in Second, default, 9);
        row.BundleRecords[0] = new RayRecord { Result = new TransportResult { Termination = TerminationCode.NoRay } };
        row.BundleRecords[1] = new RayRecord { Start = 0, Count = 2, Result = new TransportResult { Termination = TerminationCode.Escaped, Steps = 9 } };
        var counting = new CountingTransport();
        var replay = new BundleReplay<CountingTransport>(counting, row, 0);

        var all = new Recorder(int.MaxValue);
        TransportResult r = replay.Advance(neighbour, ref all);
        Assert.Equal(TerminationCode.Escaped, r.Termination);
        Assert.Equal([First, Second], all.Segments);
        var one = new Recorder(1);
        Assert.Equal(TerminationCode.Stopped, replay.Advance(neighbour, ref one).Termination);
        Assert.Equal([First], one.Segments);
        Assert.Equal(0, CountingTransport.Calls);

        var other = new Recorder(int.MaxValue);
        replay.Advance(new RayState3(new Double3(-0.25, 0, 0), new Double3(0, 0, -1)), ref other);
        Assert.Equal(1, CountingTransport.Calls);
        row.BundleRecords[1].Result.Termination = TerminationCode.Stopped; // the feed's segment cap ended it: not the whole chain
        replay.Advance(neighbour, ref other);
        Assert.Equal(2, CountingTransport.Calls);
    }

    private struct CountingTransport : IRayTransport
    {
        public static int Calls;
        public readonly TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink
        {
            Calls++;
            return new TransportResult { Termination = TerminationCode.Escaped };
        }
    }

    private struct Recorder(int stopAfter) : ISegmentSink
    {
        public readonly List<RaySeg> Segments = [];
        public readonly bool Accept(in RaySeg segment) { Segments.Add(segment); return Segments.Count < stopAfter; }
    }
}
