using System;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// A row's rays for the lane-parallel GRIN transport (<see cref="GrinLaneTransport"/>), collected as
/// <see cref="ChainSink{TStart}"/> collects one ray's (same cap, same start states): the camera rays into the row's chain
/// buffer and records, the neighbours of their ray bundles (<see cref="BundleReplay{TTransport}"/>) into the bundle buffer
/// and records. Each lane gathers its ray's chain apart, and a finished ray's chain is appended whole, so every record's
/// chain is contiguous although rays end in any order.
/// </summary>
internal struct GrinLaneRowFeed : IGrinRayFeed
{
    private readonly GrinLaneRowScratch _scratch;
    private readonly int _count, _cap;
    private int _next;

    /// <summary>Rays 0..<paramref name="count"/>−1 of <paramref name="scratch"/>, each into the buffer and record slot it names.</summary>
    public GrinLaneRowFeed(GrinLaneRowScratch scratch, int count, int maxSegmentsPerRay)
    {
        _scratch = scratch; _count = count; _cap = maxSegmentsPerRay; _next = 0;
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
        int ray = s.RayOfLane[lane];
        bool bundle = s.IsBundle[ray];
        SegmentChainBuffer<RayState3> destination = bundle ? s.Bundle : s.Row, chain = s.Chains[lane];
        int start = destination.Count;
        ReadOnlySpan<RaySeg> segments = chain.Slice(0, chain.Count);
        ReadOnlySpan<RayState3> starts = chain.Starts(0, chain.Count);
        ReadOnlySpan<int> steps = chain.Steps(0, chain.Count);
        for (int i = 0; i < segments.Length; i++) destination.Add(in segments[i], in starts[i], steps[i]);
        (bundle ? s.BundleRecords : s.Records)[s.Slot[ray]] = new RayRecord { Start = start, Count = segments.Length, Result = result, Weight = s.Weight[ray] };
    }
}

/// <summary>
/// One worker's reusable buffers for <see cref="GrinLaneRowFeed"/>: the row's rays with their record slots, weights and
/// kinds; each lane's chain; the row's camera chains and records; and its bundle neighbours' starts, chains and records
/// (two per camera sample: film x and film y), which the row's shading replays while <see cref="ShadingRow"/> names it.
/// </summary>
internal sealed class GrinLaneRowScratch
{
    public readonly SegmentChainBuffer<RayState3> Row = new(), Bundle = new();
    public RayRecord[] Records = [], BundleRecords = [];
    public RayState3[] Rays = [], BundleStarts = [];
    public int[] Slot = [];
    public double[] Weight = [];
    public bool[] IsBundle = [];
    public readonly int[] RayOfLane = new int[8], PendingSteps = new int[8];
    public readonly RayState3[] Pending = new RayState3[8];
    public readonly SegmentChainBuffer<RayState3>[] Chains = new SegmentChainBuffer<RayState3>[8];

    /// <summary>The film row whose bundle neighbours are traced here while it is shaded (−1: none), and its samples.</summary>
    public int ShadingRow = -1, Sample0, Samples;

    /// <summary>The renderer shading <see cref="ShadingRow"/> (another renderer on this thread must not read its neighbours).</summary>
    public object? ShadingOwner;

    public GrinLaneRowScratch()
    {
        for (int i = 0; i < Chains.Length; i++) Chains[i] = new SegmentChainBuffer<RayState3>();
    }

    /// <summary>Room for <paramref name="samples"/> camera samples and their bundle neighbours.</summary>
    public void Ensure(int samples)
    {
        if (Records.Length >= samples) return;
        Records = new RayRecord[samples];
        BundleRecords = new RayRecord[2 * samples]; BundleStarts = new RayState3[2 * samples];
        int rays = 3 * samples;
        Rays = new RayState3[rays]; Slot = new int[rays]; Weight = new double[rays]; IsBundle = new bool[rays];
    }

    [ThreadStatic] private static GrinLaneRowScratch? _perThread;

    /// <summary>The calling thread's scratch.</summary>
    public static GrinLaneRowScratch ForThread() => _perThread ??= new GrinLaneRowScratch();

    /// <summary>The calling thread's scratch if it has one (no allocation).</summary>
    public static GrinLaneRowScratch? OfThread => _perThread;
}
