using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// A GRIN transport's rays where space holds no field: each ray flies straight from its start to the escape sphere in
/// one exact segment, which is what <see cref="GrinTransport"/>'s vacuum branch emits (with no field box ahead its
/// flight ends at the sphere, and no jump surface lies on it). Pass-2 can then test that one segment directly instead of
/// driving the transport through a segment sink: the segment, the hit and the reported result are the same, bit for bit.
/// </summary>
public readonly struct StraightFlight
{
    /// <summary>Radius of the escape sphere (<see cref="TransportSettings.EscapeRadius"/>).</summary>
    public double EscapeRadius { get; }

    public StraightFlight(double escapeRadius) { EscapeRadius = escapeRadius; }

    /// <summary>The one segment of the ray from <paramref name="start"/>: to the escape sphere, with no envelope.</summary>
    public RaySeg Segment(in RayState3 start)
    {
        double t = GrinTransport.EscapeDistance(start.Position, start.Direction, EscapeRadius);
        return new RaySeg(start.Position, start.Position + start.Direction * t, start.PathLength + t, 0);
    }

    /// <summary>The state the transport reports as the segment's start (the ray's own start, no interface loss yet).</summary>
    public static RayState3 SegmentStart(in RayState3 start) =>
        new() { Position = start.Position, Direction = start.Direction, PathLength = start.PathLength };

    /// <summary>
    /// What the transport returns for the ray of <paramref name="segment"/> leaving along <paramref name="direction"/>:
    /// one step and one segment, stopped where its sink refused the segment (a hit, or a cap of one segment), escaped otherwise.
    /// </summary>
    public static TransportResult Result(in RaySeg segment, Double3 direction, bool stopped) => new()
    {
        Termination = stopped ? TerminationCode.Stopped : TerminationCode.Escaped,
        Final = new RayState3(segment.B, direction, segment.TraveledB),
        Steps = 1,
        Segments = 1,
    };
}

/// <summary>A transport that can say whether all of its rays are <see cref="StraightFlight"/>s.</summary>
public interface IStraightFlightTransport
{
    /// <summary>True (with the flight) where every ray of this transport flies straight to the escape sphere in one segment.</summary>
    bool TryStraightFlight(out StraightFlight flight);
}
