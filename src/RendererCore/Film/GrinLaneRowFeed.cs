using System;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// A row's camera rays for the lane-parallel GRIN transport (<see cref="GrinLaneTransport"/>), collected into the row's
/// chain buffer and records as <see cref="ChainSink{TStart}"/> collects one ray's (same cap, same start states): each lane
/// gathers its ray's chain apart, and a finished ray's chain is appended whole, so every record's chain is contiguous
/// although rays end in any order. The row is then shaded from them as a deferred Pass-1's rows are.
/// </summary>
internal struct GrinLaneRowFeed : IGrinRayFeed
{
    private readonly GrinLaneRowScratch _scratch;
    private readonly SegmentChainBuffer<RayState3> _row;
    private readonly RayRecord[] _records;
    private readonly int _count, _cap;
    private int _next;

    /// <summary>Rays 0..<paramref name="count"/>−1 of <paramref name="scratch"/> into <paramref name="row"/> and <paramref name="records"/>.</summary>
    public GrinLaneRowFeed(GrinLaneRowScratch scratch, int count, SegmentChainBuffer<RayState3> row, RayRecord[] records, int maxSegmentsPerRay)
    {
        _scratch = scratch; _count = count; _row = row; _records = records; _cap = maxSegmentsPerRay; _next = 0;
    }

    public bool TryNext(int lane, out RayState3 ray)
    {
        ray = default;
        if (_next >= _count) return false;
        GrinLaneRowScratch s = _scratch;
        s.RayOfLane[lane] = _next;
        s.Chains[lane].Clear();
        ray = s.Rays[_next++];
        return true;
    }

    public readonly void SegmentStart(int lane, in RayState3 start, int steps)
    {
        _scratch.Pending[lane] = start;
        _scratch.PendingSteps[lane] = steps;
    }

    public readonly bool Accept(int lane, in RaySeg segment)
    {
        SegmentChainBuffer<RayState3> chain = _scratch.Chains[lane];
        chain.Add(in segment, in _scratch.Pending[lane], _scratch.PendingSteps[lane]);
        return chain.Count < _cap;
    }

    public readonly void Finished(int lane, in TransportResult result)
    {
        GrinLaneRowScratch s = _scratch;
        int ray = s.RayOfLane[lane], start = _row.Count;
        SegmentChainBuffer<RayState3> chain = s.Chains[lane];
        ReadOnlySpan<RaySeg> segments = chain.Slice(0, chain.Count);
        ReadOnlySpan<RayState3> starts = chain.Starts(0, chain.Count);
        ReadOnlySpan<int> steps = chain.Steps(0, chain.Count);
        for (int i = 0; i < segments.Length; i++) _row.Add(in segments[i], in starts[i], steps[i]);
        _records[s.Slot[ray]] = new RayRecord { Start = start, Count = segments.Length, Result = result, Weight = s.Weight[ray] };
    }
}

/// <summary>One worker's reusable buffers for <see cref="GrinLaneRowFeed"/>: the row's rays, their record slots and weights, each lane's chain, the row's chains and records.</summary>
internal sealed class GrinLaneRowScratch
{
    public readonly SegmentChainBuffer<RayState3> Row = new();
    public RayRecord[] Records = [];
    public RayState3[] Rays = [];
    public int[] Slot = [];
    public double[] Weight = [];
    public readonly int[] RayOfLane = new int[8], PendingSteps = new int[8];
    public readonly RayState3[] Pending = new RayState3[8];
    public readonly SegmentChainBuffer<RayState3>[] Chains = new SegmentChainBuffer<RayState3>[8];

    public GrinLaneRowScratch()
    {
        for (int i = 0; i < Chains.Length; i++) Chains[i] = new SegmentChainBuffer<RayState3>();
    }

    /// <summary>Room for <paramref name="rays"/> rays.</summary>
    public void Ensure(int rays)
    {
        if (Rays.Length >= rays) return;
        Rays = new RayState3[rays]; Slot = new int[rays]; Weight = new double[rays]; Records = new RayRecord[rays];
    }

    [ThreadStatic] private static GrinLaneRowScratch? _perThread;

    /// <summary>The calling thread's scratch.</summary>
    public static GrinLaneRowScratch ForThread() => _perThread ??= new GrinLaneRowScratch();
}
