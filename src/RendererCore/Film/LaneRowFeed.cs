using System;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// A row's camera rays for the lane-parallel geodesic transport, collected into the row's chain buffer and records as
/// <see cref="ChainSink{TStart}"/> collects one ray's (same cap, same start states): each lane gathers its ray's chain
/// apart, and a finished ray's chain is appended whole, so every record's chain is contiguous although rays end in any
/// order. The deferred shading of the row then reads them as it reads a deferred Pass-1's. Where nothing reads a chain
/// (no geometry to test it against, no overlay) the feed only counts each ray's segments for the cap and records empty
/// chains: Pass-2 then shades each ray from its result alone, as it would after testing the whole chain and finding
/// nothing.
/// </summary>
internal struct LaneRowFeed : IGeodesicRayFeed
{
    private readonly LaneRowScratch _scratch;
    private readonly SegmentChainBuffer<GeodesicSegmentStart> _row;
    private readonly RayRecord[] _records;
    private readonly int _count, _cap;
    private readonly bool _keepChains;
    private int _next;

    /// <summary>
    /// Rays 0..<paramref name="count"/>−1 of <paramref name="scratch"/> into <paramref name="row"/> and <paramref name="records"/>;
    /// with <paramref name="keepChains"/> false the records' chains are empty (nothing will read them).
    /// </summary>
    public LaneRowFeed(LaneRowScratch scratch, int count, SegmentChainBuffer<GeodesicSegmentStart> row, RayRecord[] records, int maxSegmentsPerRay,
        bool keepChains = true)
    {
        _scratch = scratch; _count = count; _row = row; _records = records; _cap = maxSegmentsPerRay; _keepChains = keepChains; _next = 0;
    }

    public bool TryNext(int lane, out RayState3 ray)
    {
        ray = default;
        if (_next >= _count) return false;
        LaneRowScratch s = _scratch;
        s.RayOfLane[lane] = _next;
        s.Chains[lane].Clear();
        s.SegmentsOfLane[lane] = 0;
        ray = s.Rays[_next++];
        return true;
    }

    public readonly void SegmentStart(int lane, in GeodesicSegmentStart start, int steps)
    {
        if (!_keepChains) return;
        _scratch.Pending[lane] = start;
        _scratch.PendingSteps[lane] = steps;
    }

    public readonly bool Accept(int lane, in RaySeg segment)
    {
        if (!_keepChains) return ++_scratch.SegmentsOfLane[lane] < _cap;
        SegmentChainBuffer<GeodesicSegmentStart> chain = _scratch.Chains[lane];
        chain.Add(in segment, in _scratch.Pending[lane], _scratch.PendingSteps[lane]);
        return chain.Count < _cap;
    }

    public readonly void Finished(int lane, in GeodesicResult result)
    {
        LaneRowScratch s = _scratch;
        int ray = s.RayOfLane[lane], start = _row.Count;
        if (!_keepChains)
        {
            _records[s.Slot[ray]] = new RayRecord { Start = start, Count = 0, Result = result.Transport, Weight = s.Weight[ray] };
            return;
        }
        SegmentChainBuffer<GeodesicSegmentStart> chain = s.Chains[lane];
        ReadOnlySpan<RaySeg> segments = chain.Slice(0, chain.Count);
        ReadOnlySpan<GeodesicSegmentStart> starts = chain.Starts(0, chain.Count);
        ReadOnlySpan<int> steps = chain.Steps(0, chain.Count);
        for (int i = 0; i < segments.Length; i++) _row.Add(in segments[i], in starts[i], steps[i]);
        _records[s.Slot[ray]] = new RayRecord { Start = start, Count = segments.Length, Result = result.Transport, Weight = s.Weight[ray] };
    }
}

/// <summary>One worker's reusable buffers for <see cref="LaneRowFeed"/>: the row's rays, their record slots and weights, each lane's chain, the row's chains and records.</summary>
internal sealed class LaneRowScratch
{
    public readonly SegmentChainBuffer<GeodesicSegmentStart> Row = new();
    public RayRecord[] Records = [];
    public RayState3[] Rays = [];
    public int[] Slot = [];
    public double[] Weight = [];
    public readonly int[] RayOfLane = new int[8], PendingSteps = new int[8], SegmentsOfLane = new int[8];
    public readonly GeodesicSegmentStart[] Pending = new GeodesicSegmentStart[8];
    public readonly SegmentChainBuffer<GeodesicSegmentStart>[] Chains = new SegmentChainBuffer<GeodesicSegmentStart>[8];

    public LaneRowScratch()
    {
        for (int i = 0; i < Chains.Length; i++) Chains[i] = new SegmentChainBuffer<GeodesicSegmentStart>();
    }

    /// <summary>Room for <paramref name="rays"/> rays.</summary>
    public void Ensure(int rays)
    {
        if (Rays.Length >= rays) return;
        Rays = new RayState3[rays]; Slot = new int[rays]; Weight = new double[rays]; Records = new RayRecord[rays];
    }

    [ThreadStatic] private static LaneRowScratch? _perThread;

    /// <summary>The calling thread's scratch.</summary>
    public static LaneRowScratch ForThread() => _perThread ??= new LaneRowScratch();
}
