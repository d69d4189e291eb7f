using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Geometry;

/// <summary>
/// Pass-2 of a ray that flies straight (<see cref="StraightFlight"/>): its one segment goes to the ray's hit search as
/// the transport would hand it over through <see cref="RefinedFirstHitSink{TTransport, TStart, TGeometry, TInner}"/>,
/// with no transport loop or sink in between; the search ends in the same state and the result is the transport's.
/// </summary>
public static class StraightRayHits
{
    /// <summary>
    /// Traces the ray from <paramref name="start"/> through <paramref name="search"/> (fresh or restarted for it), under a
    /// cap of <paramref name="segmentCap"/> segments per ray (a cap of one stops the ray at its first segment).
    /// </summary>
    /// <exception cref="NotSupportedException">The search's start states are not <see cref="RayState3"/> (a straight flight is a GRIN transport's).</exception>
    public static TransportResult Trace<TTransport, TStart, TGeometry>(in StraightFlight flight, in RayState3 start, int segmentCap,
        ref RayHitSearch<TTransport, TStart, TGeometry> search)
        where TTransport : struct, IRayTransport<TStart>
        where TStart : struct
        where TGeometry : struct, IGeometryQueryProvider
    {
        if (typeof(TStart) != typeof(RayState3)) throw new NotSupportedException("a straight flight's segment starts are RayState3 (GRIN transport)");
        RaySeg segment = flight.Segment(in start);
        RayState3 segmentStart = StraightFlight.SegmentStart(in start);
        bool stopped = !search.Offer(in segment, in Unsafe.As<RayState3, TStart>(ref segmentStart), 1) || segmentCap <= 1;
        return StraightFlight.Result(in segment, start.Direction, stopped);
    }

    /// <summary>
    /// Whether the ray from <paramref name="start"/> meets a surface of <paramref name="geometry"/> on its way out: what a
    /// fresh search under <paramref name="policy"/> finds on the ray's one segment (a segment with no envelope is never
    /// refined, so its chord test is the whole search), with the broadphase candidates it counted.
    /// </summary>
    public static bool Meets<TGeometry>(in StraightFlight flight, in RayState3 start, in TGeometry geometry, in RefinePolicy policy, out int candidates)
        where TGeometry : struct, IGeometryQueryProvider
    {
        candidates = 0;
        RaySeg segment = flight.Segment(in start);
        if (!policy.AnyGeometry || segment.Universe >= policy.GeometryUniverses) return false;
        return geometry.ClosestHit(in segment, out _, out candidates);
    }
}
