using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Caps a spawned ray's segments like a camera ray's; keeps nothing.</summary>
internal struct SegmentCap(int cap) : ISegmentSink
{
    private int _count;
    public bool Accept(in RaySeg segment) => ++_count < cap;
}
