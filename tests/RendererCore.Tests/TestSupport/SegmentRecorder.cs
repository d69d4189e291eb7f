using System.Collections.Generic;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Tests.TestSupport;

/// <summary>Test sink that keeps every segment; optionally stops the ray once it has travelled a given length.</summary>
public struct SegmentRecorder : ISegmentSink
{
    public readonly List<RaySeg> Segments;
    private readonly double _stopAfterLength;

    public SegmentRecorder() : this(double.PositiveInfinity) { }

    public SegmentRecorder(double stopAfterLength)
    {
        Segments = new List<RaySeg>();
        _stopAfterLength = stopAfterLength;
    }

    public bool Accept(in RaySeg segment)
    {
        Segments.Add(segment);
        return segment.TraveledB < _stopAfterLength;
    }
}

/// <summary>Allocation-free sink that only counts, for the zero-allocation test.</summary>
public struct CountingSink : ISegmentSink
{
    public long Count;
    public double LastTraveled;

    public bool Accept(in RaySeg segment)
    {
        Count++;
        LastTraveled = segment.TraveledB;
        return true;
    }
}
