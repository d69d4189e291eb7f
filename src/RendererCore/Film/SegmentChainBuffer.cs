using System;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// The segment chains of one film row between Pass-1 and Pass-2. Reused band after band, so memory is
/// O(rows per band × segments per ray), never O(pixels × steps).
/// </summary>
public sealed class SegmentChainBuffer
{
    private RaySeg[] _segments = new RaySeg[1024];
    // Parallel to _segments: the ray state at each segment's start, for curved-hit refinement (not part of RaySeg).
    private RayState3[] _starts = new RayState3[1024];

    public int Count { get; private set; }

    public void Clear() => Count = 0;

    public void Add(in RaySeg seg) => Add(seg, default);

    /// <summary>Appends a segment and the ray state at its start.</summary>
    public void Add(in RaySeg seg, in RayState3 start)
    {
        if (Count == _segments.Length)
        {
            Array.Resize(ref _segments, _segments.Length * 2);
            Array.Resize(ref _starts, _segments.Length);
        }
        _starts[Count] = start;
        _segments[Count++] = seg;
    }

    public ReadOnlySpan<RaySeg> Slice(int start, int count) => _segments.AsSpan(start, count);

    /// <summary>Start states of the segments <see cref="Slice"/> returns for the same range.</summary>
    public ReadOnlySpan<RayState3> Starts(int start, int count) => _starts.AsSpan(start, count);
}

/// <summary>Sink that appends a ray's segments and their start states to a row buffer, up to a per-ray cap.</summary>
public struct ChainSink : ISegmentSink, ISegmentStartSink
{
    private readonly SegmentChainBuffer _buffer;
    private readonly int _cap;
    private RayState3 _pendingStart;
    public int Count;

    public ChainSink(SegmentChainBuffer buffer, int maxSegmentsPerRay) { _buffer = buffer; _cap = maxSegmentsPerRay; Count = 0; _pendingStart = default; }

    public void SegmentStart(in RayState3 state) => _pendingStart = state;

    public bool Accept(in RaySeg segment)
    {
        _buffer.Add(in segment, in _pendingStart);
        return ++Count < _cap;
    }
}
