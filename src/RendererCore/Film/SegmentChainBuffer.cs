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

    public int Count { get; private set; }

    public void Clear() => Count = 0;

    public void Add(in RaySeg seg)
    {
        if (Count == _segments.Length) Array.Resize(ref _segments, _segments.Length * 2);
        _segments[Count++] = seg;
    }

    public ReadOnlySpan<RaySeg> Slice(int start, int count) => _segments.AsSpan(start, count);
}

/// <summary>Sink that appends a ray's segments to a row buffer, up to a per-ray cap.</summary>
public struct ChainSink : ISegmentSink
{
    private readonly SegmentChainBuffer _buffer;
    private readonly int _cap;
    public int Count;

    public ChainSink(SegmentChainBuffer buffer, int maxSegmentsPerRay) { _buffer = buffer; _cap = maxSegmentsPerRay; Count = 0; }

    public bool Accept(in RaySeg segment)
    {
        _buffer.Add(in segment);
        return ++Count < _cap;
    }
}
