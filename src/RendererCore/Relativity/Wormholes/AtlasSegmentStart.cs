using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>What kind of path an atlas segment stands for, which says how <see cref="WormholeAtlasTransport{TProfile, TIntegrator}.Retrace{TSink}"/> re-integrates it.</summary>
public enum AtlasSegmentKind : byte
{
    /// <summary>A straight run in a universe (RadiusBound 0: nothing to re-integrate).</summary>
    Straight,
    /// <summary>One step of a wormhole chart's integration (the integrated passage, or a piece of a re-integrated one).</summary>
    Chart,
    /// <summary>The tabled passage's chord from the ball entry to the path's middle (the throat, or the turning point).</summary>
    TabledEntryHalf,
    /// <summary>The tabled passage's chord from the path's middle to the ball exit.</summary>
    TabledExitHalf,
}

/// <summary>
/// Where an atlas segment starts, as curved-hit refinement needs it to re-integrate the segment: its kind; the
/// universe and world path length at its start; for every in-ball kind the wormhole, the side and the world state at
/// which the ray entered the ball (which fix the chart's turned frame, <see cref="WormholeChart{TProfile}.TurnedFor"/>);
/// for <see cref="AtlasSegmentKind.Chart"/> the chart state itself.
/// </summary>
public readonly struct AtlasSegmentStart
{
    public readonly AtlasSegmentKind Kind;
    /// <summary>Universe the segment starts in.</summary>
    public readonly int Universe;
    /// <summary>In a ball: its wormhole and the side the ray entered by (−1 when the segment is straight).</summary>
    public readonly int Wormhole, Side;
    /// <summary>Straight: the segment's start (position, direction). In a ball: where and how the ray entered the ball, in the entry universe.</summary>
    public readonly RayState3 Entry;
    /// <summary>World path length at the segment's start.</summary>
    public readonly double PathLength;
    /// <summary>The chart state at the segment's start (<see cref="AtlasSegmentKind.Chart"/> only).</summary>
    public readonly GeodesicSegmentStart Chart;

    public AtlasSegmentStart(AtlasSegmentKind kind, int universe, int wormhole, int side, in RayState3 entry, double pathLength, in GeodesicSegmentStart chart)
    {
        Kind = kind; Universe = universe; Wormhole = wormhole; Side = side; Entry = entry; PathLength = pathLength; Chart = chart;
    }

    /// <summary>A straight run from <paramref name="at"/> (position, unit direction, path length) in <paramref name="universe"/>.</summary>
    public static AtlasSegmentStart Straight(int universe, in RayState3 at) => new(AtlasSegmentKind.Straight, universe, -1, 1, in at, at.PathLength, default);
}
