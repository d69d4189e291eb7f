using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// Curved-hit refinement through the atlas: the bound of a tabled chord and the re-integration of any in-ball segment,
/// so that a tabled passage is integrated only where its capsule touches a surface, and only the half that does.
/// </summary>
public readonly partial struct WormholeAtlasTransport<TProfile, TIntegrator>
{
    /// <summary>
    /// Uncertainty of a tabled sweep that the chord bounds allow for, in rad per max(1, Δψ), on top of ten times the table's
    /// largest measured miss (<see cref="ThroatDeflection.MaxSweepError"/>, absolute): 100 times the table's refinement
    /// bound (<see cref="ThroatDeflection.Tolerance"/>). The largest check-ray miss measured at the default settings is
    /// 1.6e-5 rad at Δψ ≈ 20 (docs/VALIDATION.md), where this margin alone is 2e-3; the rays a table may miss by more than its
    /// tolerance are those within 1e-6 of b_c, whose sweep is far beyond <see cref="MaxBoundedSweep"/>, so they take the ball's bound.
    /// </summary>
    public const double SweepMargin = 1e-4;

    /// <summary>Widest sweep a chord's sector bound is used for (rad); a wider one takes the ball's bound, 2R.</summary>
    public const double MaxBoundedSweep = 2 * Math.PI / 3;

    /// <summary>
    /// A bound on how far a path in a mouth's ball strays from the chord <paramref name="a"/>→<paramref name="b"/> (both in
    /// the ray's plane, mouth-frame chart units, the ball entry on +x, the sweep towards +y), given that the path lies in the
    /// annular sector <paramref name="inner"/> ≤ r ≤ <paramref name="outer"/>, <paramref name="from"/> ≤ φ ≤ <paramref name="to"/>.
    /// </summary>
    /// <remarks>
    /// Why the path lies there: the wormhole is spherically symmetric, so the ray stays in the plane of its entry point and
    /// direction, and its azimuth grows monotonically (dφ/dλ = L/r² &gt; 0); in the ball r ≤ R; r never falls below the throat
    /// radius ρ (the profile's least r) and, with Φ ≡ 0, a ray turned back never comes closer than r = b, where (dℓ/dλ)² =
    /// 1 − b²/r² vanishes. The path is symmetric about its middle (r(ℓ) even), so the middle lies at half the sweep.
    /// The bound: for Δφ = to − from &lt; π the sector lies in the polygon of its corners (R, from), (R, to), (inner, to),
    /// (inner, from) and the outer arc's tangent point (R / cos(Δφ/2), mid), and the distance from a segment is convex, so
    /// its largest value over the polygon is at a corner. Wider sectors take 2R, which holds for any point of the ball (the
    /// chord's end on the sphere is within 2R of it). A margin of 1e-9·R covers rounding in the frame maps.
    /// </remarks>
    public static double TabledPathBound(double from, double to, double inner, double outer, Double3 a, Double3 b)
    {
        double ball = 2 * outer;
        if (!(to - from <= MaxBoundedSweep)) return ball;
        double mid = 0.5 * (from + to), tangent = outer / Math.Cos(0.5 * (to - from));
        double far = 0;
        foreach ((double r, double phi) in (ReadOnlySpan<(double, double)>)[(outer, from), (outer, to), (inner, to), (inner, from), (tangent, mid)])
        {
            (double s, double c) = Math.SinCos(phi);
            far = Math.Max(far, DistanceToSegment(new Double3(r * c, r * s, 0), a, b));
        }
        return Math.Min(ball, far) + 1e-9 * outer;
    }

    /// <summary>
    /// A bound on how far the entry half of a tabled passage strays from its chord, from the entry (R, 0) to the tabled
    /// middle (<paramref name="inner"/>, <paramref name="halfSweep"/>) in the ray's plane (mouth-frame chart units); the exit
    /// half, its mirror image about the middle's radius, takes the same bound plus 2·<paramref name="margin"/>·R.
    /// </summary>
    /// <remarks>
    /// Why the half lies where this bounds it: besides the sector of <see cref="TabledPathBound"/> (r from <paramref name="inner"/>
    /// to R, φ growing from 0 to the middle's α), the flare never opens faster than flat space (|dr/dℓ| ≤ 1: the compact
    /// flare's dr/dℓ is a smoothstep), so along the path |dφ/dr| = (b/r²)(1 − b²/r²)^(−1/2)·dℓ/dr is at least the straight
    /// line's. From the entry down to radius r the ray therefore sweeps at least what the straight line of impact parameter b
    /// through the entry point sweeps, and from r down to the middle at least what the straight line of impact parameter b
    /// through the middle sweeps: the half lies between those two lines (each at distance b from the centre). With α at most
    /// the tabled half-sweep plus <paramref name="margin"/>, the region's convex hull has the corners: the entry; the outer
    /// arc's end on the second line and its tangent point; the middle; and where the first line meets the inner circle (or
    /// the middle's radius). The distance from the chord is convex, so its largest value over the hull is at a corner. The
    /// exit half is the entry half mirrored about the true middle's radius (the profile is even, the geodesic reversible),
    /// which lies within the margin of the tabled one: mirroring about it instead turns points by at most 2·margin, so by
    /// 2·margin·R. Where the lines do not close a region (only when the table misses by more than its margin) or the
    /// outer arc is wider than <see cref="MaxBoundedSweep"/>, it is <see cref="TabledPathBound"/>'s sector bound.
    /// </remarks>
    public static double HalfPathBound(double b, double inner, double outer, double halfSweep, double margin)
    {
        double high = halfSweep + margin;
        (double sm, double cm) = Math.SinCos(halfSweep);
        Double3 entry = new(outer, 0, 0), middle = new(inner * cm, inner * sm, 0);
        double sector = TabledPathBound(0, high, inner, outer, entry, middle);
        double atOuter = Math.Asin(Math.Min(1, b / outer)), atInner = Math.Asin(Math.Min(1, b / inner));
        // The second line (through the middle) meets the ball's sphere at φ = α − (asin(b/inner) − asin(b/R)).
        double arcEnd = high - (atInner - atOuter);
        if (!(arcEnd >= 0) || !(arcEnd <= MaxBoundedSweep)) return sector;
        // The first line (the entry's straight continuation) reaches the inner circle at φ = asin(b/inner) − asin(b/R), or the middle's radius first.
        double firstAtInner = atInner - atOuter;
        (double r1, double phi1) = firstAtInner <= high ? (inner, firstAtInner) : (b / Math.Sin(Math.Min(0.5 * Math.PI, high + atOuter)), high);
        double far = 0;
        foreach ((double r, double phi) in (ReadOnlySpan<(double, double)>)[(outer, arcEnd), (outer / Math.Cos(0.5 * arcEnd), 0.5 * arcEnd), (inner, high), (r1, phi1)])
        {
            (double s, double c) = Math.SinCos(phi);
            far = Math.Max(far, DistanceToSegment(new Double3(r * c, r * s, 0), entry, middle));
        }
        return Math.Min(sector, far + 1e-9 * outer);
    }

    private static double DistanceToSegment(Double3 x, Double3 a, Double3 b)
    {
        Double3 ab = b - a;
        double length2 = ab.LengthSquared(), t = length2 > 0 ? Math.Clamp(Double3.Dot(x - a, ab) / length2, 0, 1) : 0;
        return (x - (a + ab * t)).Length();
    }

    /// <summary>
    /// Re-integrates a segment from its start: a straight run as one piece; a chart step in pieces of one integrator step each
    /// (<see cref="GeodesicTransport{TMetric, TIntegrator}.Retrace{TSink}"/>); a tabled half by integrating the chart from the
    /// ball entry to the path's middle, or from the middle's state
    /// (built from the table: at half the sweep, at radius ρ or b, moving as impact parameter b and Φ ≡ 0 say) out of the
    /// ball. A tabled chord's pieces are the chart's accepted steps, each with its own bound and start, whatever
    /// <paramref name="arcLength"/> and <paramref name="maxPieceLength"/> say; they may run a little past the chord's end
    /// (the step that passes the middle, or leaves the ball), which is the ray's true path all the same.
    /// </summary>
    public TransportResult Retrace<TSink>(in AtlasSegmentStart from, double arcLength, double maxPieceLength, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<AtlasSegmentStart>
    {
        if (from.Kind == AtlasSegmentKind.Straight)
        {
            Double3 end = from.Entry.Position + from.Entry.Direction * arcLength;
            sink.SegmentStart(in from, 1);
            sink.Accept(new RaySeg(from.Entry.Position, end, from.PathLength + arcLength, 0, from.Universe));
            return new TransportResult
            {
                Termination = TerminationCode.Escaped, Steps = 1, Segments = 1, Universe = from.Universe,
                Final = new RayState3 { Position = end, Direction = from.Entry.Direction, PathLength = from.PathLength + arcLength },
            };
        }
        WormholeChart<TProfile> chart = _graph.Wormhole(from.Wormhole).TurnedFor(from.Entry.Position, from.Entry.Direction, from.Side);
        if (from.Kind == AtlasSegmentKind.Chart)
        {
            var pieces = new PieceSink<TSink>(sink, in chart, in from, from.Chart.PathLength, toMiddle: false);
            TransportResult r = _charts[from.Wormhole].Retrace(in from.Chart, arcLength, maxPieceLength, ref pieces);
            sink = pieces.Inner;
            return r;
        }
        RayState4 launch = from.Kind == AtlasSegmentKind.TabledExitHalf ? Middle(in chart, in from) : Launch(in chart, from.Entry.Position, from.Entry.Direction, from.Side);
        var placed = new PieceSink<TSink>(sink, in chart, in from, 0, toMiddle: from.Kind == AtlasSegmentKind.TabledEntryHalf);
        GeodesicResult g = _charts[from.Wormhole].Advance(in launch, ref placed, ref placed);
        sink = placed.Inner;
        return g.Transport;
    }

    /// <summary>The chart state of a ray at world point <paramref name="p"/> moving along <paramref name="d"/> near the mouth on <paramref name="side"/>, in <paramref name="chart"/>'s turned frame.</summary>
    private RayState4 Launch(in WormholeChart<TProfile> chart, Double3 p, Double3 d, int side)
    {
        Vector4d x = chart.WorldToChart(p, side);
        Vector4d k = chart.DirectionToChart(in x, d);
        return new RayState4(in x, new Vector4d(_timeDirection * k[0], k[1], k[2], k[3]));
    }

    /// <summary>
    /// The chart state at the middle of a tabled passage entered at <paramref name="from"/>'s entry, in the chart turned for
    /// it (the ray in the equator θ = π/2, entering at φ = 0, sweeping towards +φ): φ = half the tabled sweep; a crossing ray
    /// at the throat (ℓ = 0, just on the far side, so its first piece lies there) moving on with k^ℓ = ∓√(1 − b²/ρ²); a ray
    /// turned back at its turning point r = b with k^ℓ = 0; k^φ = b/r², k^t = 1 (Φ ≡ 0), a null vector.
    /// </summary>
    private RayState4 Middle(in WormholeChart<TProfile> chart, in AtlasSegmentStart from)
    {
        MouthPlacement entry = chart.Mouth(from.Side);
        Double3 local = entry.PointToLocal(from.Entry.Position);
        double b = Double3.Cross(local, entry.DirectionToLocal(from.Entry.Direction)).Length();
        ThroatDeflection table = _deflections![from.Wormhole].Value;
        bool crosses = table.Passage(b, out double sweep, out _);
        double phi = 0.5 * sweep, r, l, kl;
        if (crosses)
        {
            r = table.Critical;
            l = -from.Side * 1e-12 * r;
            kl = -from.Side * Math.Sqrt(Math.Max(0, 1 - b * b / (r * r)));
        }
        else
        {
            r = b;
            // ℓ of the turning point from its areal radius (the chart map's own inverse).
            l = chart.WorldToChart(entry.PointToWorld(new Double3(b, 0, 0)), from.Side)[1];
            kl = 0;
        }
        return new RayState4(new Vector4d(0, l, 0.5 * Math.PI, phi), new Vector4d(_timeDirection, kl, 0, b / (r * r)));
    }

    /// <summary>
    /// Places re-integrated chart pieces in the world of the side each starts on (as the integrated passage does) and hands
    /// their start states on; for an entry half, declines the first piece that starts past the path's middle (moving away
    /// from the throat: ℓ·k^ℓ &gt; 0).
    /// </summary>
    private struct PieceSink<TSink> : ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
        where TSink : struct, ISegmentSink, ISegmentStartSink<AtlasSegmentStart>
    {
        public TSink Inner;
        private readonly WormholeChart<TProfile> _chart;
        private readonly AtlasSegmentStart _from;
        private readonly bool _toMiddle;
        private double _chartTraveled, _traveled;
        private GeodesicSegmentStart _pending;
        private int _steps;

        public PieceSink(TSink inner, in WormholeChart<TProfile> chart, in AtlasSegmentStart from, double chartTraveled, bool toMiddle)
        {
            Inner = inner; _chart = chart; _from = from; _toMiddle = toMiddle;
            _chartTraveled = chartTraveled; _traveled = from.PathLength; _pending = default; _steps = 0;
        }

        public void SegmentStart(in GeodesicSegmentStart start, int steps) { _pending = start; _steps = steps; }

        public bool Accept(in RaySeg segment)
        {
            if (_toMiddle && _pending.State.X[1] * _pending.State.K[1] > 0) return false;
            int side = segment.Universe == 0 ? 1 : -1;
            MouthPlacement mouth = _chart.Mouth(side);
            Inner.SegmentStart(new AtlasSegmentStart(AtlasSegmentKind.Chart, mouth.Universe, _from.Wormhole, _from.Side, in _from.Entry, _traveled, in _pending), _steps);
            _traveled += mouth.Scale * (segment.TraveledB - _chartTraveled);
            _chartTraveled = segment.TraveledB;
            return Inner.Accept(new RaySeg(mouth.PointToWorld(segment.A), mouth.PointToWorld(segment.B), _traveled, segment.RadiusBound * mouth.Scale, mouth.Universe));
        }
    }
}
