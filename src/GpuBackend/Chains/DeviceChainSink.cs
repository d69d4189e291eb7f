using ILGPU;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Chains;

/// <summary>
/// The kernel's <see cref="ChainSink{TStart}"/>: a ray's segments, their start states and steps into its own slots of the
/// launch's chain buffers, declining the segment that reaches the per-ray cap as the CPU's sink does. A ray with more
/// segments than it has slots keeps counting (<see cref="Count"/>) without writing, so the host can trace it again with room.
/// </summary>
public struct DeviceChainSink<TStart> : ISegmentSink, ISegmentStartSink<TStart> where TStart : unmanaged
{
    private readonly ArrayView<RaySeg> _segments;
    private readonly ArrayView<TStart> _starts;
    private readonly ArrayView<int> _steps;
    private readonly long _first;
    private readonly int _slots, _cap;
    private TStart _pendingStart;
    private int _pendingSteps;
    public int Count;

    public DeviceChainSink(in DeviceChains<TStart> chains, long first, int slots, int maxSegmentsPerRay)
    {
        _segments = chains.Segments; _starts = chains.Starts; _steps = chains.Steps;
        _first = first; _slots = slots; _cap = maxSegmentsPerRay;
        _pendingStart = default; _pendingSteps = 0; Count = 0;
    }

    public void SegmentStart(in TStart start, int steps) { _pendingStart = start; _pendingSteps = steps; }

    public bool Accept(in RaySeg segment)
    {
        if (Count < _slots)
        {
            long at = _first + Count;
            _segments[at] = segment;
            _starts[at] = _pendingStart;
            _steps[at] = _pendingSteps;
        }
        return ++Count < _cap;
    }
}

/// <summary>A launch's chain buffers: <c>slots</c> consecutive entries per ray.</summary>
public struct DeviceChains<TStart> where TStart : unmanaged
{
    public ArrayView<RaySeg> Segments;
    public ArrayView<TStart> Starts;
    public ArrayView<int> Steps;
}
