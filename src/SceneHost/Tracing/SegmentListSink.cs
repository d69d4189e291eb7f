using System.Collections.Generic;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// Keeps every segment of one traced ray in a list (single rays only — renders stream their chains instead), and
/// stops the ray once its path is longer than <c>stopAfter</c>.
/// </summary>
internal readonly struct SegmentListSink(List<RaySeg> list, double stopAfter = double.PositiveInfinity) : ISegmentSink
{
    public bool Accept(in RaySeg segment)
    {
        list.Add(segment);
        return segment.TraveledB < stopAfter;
    }
}
