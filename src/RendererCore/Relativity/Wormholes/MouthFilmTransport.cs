using System;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// The transport of a far mouth's compositing film: camera rays leave the mouth's centre, and each is started where it
/// crosses the mouth's sphere, moving outward (straight from the centre, as if the ball were flat), then followed per ray
/// by the atlas transport in the mouth's universe. This is what a ray that left the mouth in that direction would see,
/// had it left from the centre.
/// </summary>
public readonly struct MouthFilmTransport<TProfile, TIntegrator> : IRayTransport<AtlasSegmentStart>
    where TProfile : struct, IWormholeProfile
    where TIntegrator : struct, IIntegrator<RayState4>
{
    private readonly WormholeAtlasTransport<TProfile, TIntegrator> _inner;
    private readonly double _startDistance;

    /// <param name="inner">Per-ray transport starting in the mouth's universe (without compositing).</param>
    /// <param name="mouthWorldRadius">World radius of the mouth's ball: rays start just beyond it.</param>
    public MouthFilmTransport(WormholeAtlasTransport<TProfile, TIntegrator> inner, double mouthWorldRadius)
    {
        if (inner.Composites) throw new ArgumentException("a mouth film is rendered per ray: give a transport without compositing", nameof(inner));
        _inner = inner;
        // One part in 1e9 beyond the sphere: outside it by far more than rounding, so the mouth BVH never re-enters it.
        _startDistance = mouthWorldRadius * (1 + 1e-9);
    }

    /// <summary>As the inner transport's: a film ray's segments are the atlas's own.</summary>
    public bool CanRetrace => _inner.CanRetrace;

    public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink =>
        _inner.Advance(Outside(start), ref sink);

    public TransportResult Advance<TSink, TStarts>(RayState3 start, ref TSink sink, ref TStarts starts)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<AtlasSegmentStart> =>
        _inner.Advance(Outside(start), ref sink, ref starts);

    public TransportResult Retrace<TSink>(in AtlasSegmentStart from, double arcLength, double maxPieceLength, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<AtlasSegmentStart> =>
        _inner.Retrace(in from, arcLength, maxPieceLength, ref sink);

    private RayState3 Outside(in RayState3 start) => new(start.Position + start.Direction * _startDistance, start.Direction);
}
