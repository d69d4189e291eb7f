using System;
using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// Transport through a <see cref="WormholeSceneGraph{TProfile}"/>: in a universe a ray flies in exact straight segments
/// (RadiusBound 0) to the first mouth ball ahead (one BVH query) or out to the escape sphere; inside a ball it is a null
/// geodesic of the wormhole's chart (<see cref="GeodesicTransport{TMetric, TIntegrator}"/> with the ball as its escape
/// sphere), whose segments are placed in the universe of the side they start on; leaving the ball it is mapped back to that
/// side's universe (<see cref="WormholeChart{TProfile}"/>) and flies straight again. Every segment carries its universe.
/// </summary>
/// <remarks>
/// Ends: <see cref="TerminationCode.Escaped"/> beyond the escape radius (about each universe's origin, world units) with
/// no mouth ahead; <see cref="TerminationCode.CrossingBudget"/> when a ray would pass more throats than the budget;
/// <see cref="TerminationCode.MaxSteps"/> after <see cref="MaxMouthVisits"/> balls, or when a ball's own step limit runs out;
/// <see cref="TerminationCode.Composited"/> (with compositing on) when it leaves a far mouth after passing its throat;
/// otherwise what the chart integration ended with. Observers are static and Φ ≡ 0 where universes meet, so escaped rays
/// have g = 1. Segments are re-traceable (<see cref="Retrace{TSink}"/>): curved-hit refinement re-integrates an in-ball
/// segment whose capsule touches a surface, from the chart state it starts at or, for the tabled passage's chords, from
/// the ball entry or the path's middle.
/// </remarks>
public readonly partial struct WormholeAtlasTransport<TProfile, TIntegrator> : IRayTransport<AtlasSegmentStart>
    where TProfile : struct, IWormholeProfile
    where TIntegrator : struct, IIntegrator<RayState4>
{
    private readonly WormholeSceneGraph<TProfile> _graph;
    private readonly GeodesicTransport<MorrisThorneMetric<TProfile>, TIntegrator>[] _charts;
    private readonly int _timeDirection;
    private readonly bool _composite;
    /// <summary>
    /// Per wormhole, its passage by impact parameter (tabled passage only: a ball visit costs a table look-up), built at the
    /// first visit, so a render whose rays never reach a mouth pays nothing for its table.
    /// </summary>
    private readonly Lazy<ThroatDeflection>[]? _deflections;
    /// <summary>Per mouth (2·wormhole, + 1 for mouth B): whether an object reaches into its ball (null: none does).</summary>
    private readonly bool[]? _occupied;

    /// <param name="graph">The universes and mouths.</param>
    /// <param name="settings">Integration inside the balls (its escape radius is replaced by each mouth's radius).</param>
    /// <param name="startUniverse">Universe the camera rays start in.</param>
    /// <param name="crossingBudget">Most throats a ray may pass (≥ 0).</param>
    /// <param name="escapeRadius">World radius about each universe's origin beyond which a ray with no mouth ahead has escaped; every mouth must lie inside it.</param>
    /// <param name="composite">Throat compositing: end a ray as <see cref="TerminationCode.Composited"/> where it leaves the
    /// far mouth of the first throat it passes (its exit point and direction in <see cref="TransportResult.Final"/>).</param>
    /// <param name="tabled">A ray entering a ball from outside passes it by its wormhole's <see cref="ThroatDeflection"/>
    /// table instead of being integrated: with no segment inside a ball no object reaches into, as two bounded chords in one
    /// an object does (<paramref name="occupied"/>).</param>
    /// <param name="occupied">With <paramref name="tabled"/>: per mouth (index 2·wormhole, + 1 for mouth B), whether an object
    /// reaches into its ball; a tabled visit there hands on its path as two bounded halves that curved-hit refinement can
    /// re-integrate (null: no mouth is).</param>
    /// <exception cref="ArgumentException">Bad universe, budget or radius, a mouth beyond the escape radius, an occupancy
    /// list of the wrong length, or occupied mouths of a profile other than the compact flare.</exception>
    public WormholeAtlasTransport(WormholeSceneGraph<TProfile> graph, GeodesicSettings settings, int startUniverse, int crossingBudget, double escapeRadius,
        bool composite = false, bool tabled = false, bool[]? occupied = null)
    {
        ArgumentNullException.ThrowIfNull(graph);
        if (startUniverse < 0 || startUniverse >= graph.UniverseCount)
            throw new ArgumentException($"the camera's universe {startUniverse} does not exist (0 … {graph.UniverseCount - 1})", nameof(startUniverse));
        if (crossingBudget < 0) throw new ArgumentException($"the crossing budget must be ≥ 0 (got {crossingBudget})", nameof(crossingBudget));
        if (!(escapeRadius > 0)) throw new ArgumentException($"the escape radius must be > 0 (got {escapeRadius})", nameof(escapeRadius));
        for (int u = 0; u < graph.UniverseCount; u++)
            if (graph.Extent(u) >= escapeRadius)
                throw new ArgumentException($"universe {u} has a mouth reaching {graph.Extent(u):R} from its origin, beyond the escape radius {escapeRadius:R}: rays would escape before meeting it; raise the escape radius", nameof(escapeRadius));
        if (occupied is not null && occupied.Length != 2 * graph.Wormholes.Length)
            throw new ArgumentException($"the occupancy list has {occupied.Length} entries, but there are {2 * graph.Wormholes.Length} mouths", nameof(occupied));
        // The halves meet at the middle of a symmetric path at radius ρ or b: true of an even r(ℓ) with Φ ≡ 0.
        if (occupied is not null && Array.IndexOf(occupied, true) >= 0 && typeof(TProfile) != typeof(CompactFlareProfile))
            throw new ArgumentException($"tabled passages through occupied mouths need the compact-flare profile (even r(ℓ), Φ ≡ 0), not {typeof(TProfile).Name}; use the integrated passage", nameof(occupied));
        _occupied = tabled && occupied is not null ? (bool[])occupied.Clone() : null;
        _graph = graph;
        StartUniverse = startUniverse; CrossingBudget = crossingBudget; EscapeRadius = escapeRadius;
        _composite = composite;
        _timeDirection = settings.TimeDirection;
        _charts = new GeodesicTransport<MorrisThorneMetric<TProfile>, TIntegrator>[graph.Wormholes.Length];
        for (int w = 0; w < _charts.Length; w++)
        {
            ref readonly WormholeChart<TProfile> chart = ref graph.Wormhole(w);
            var inBall = new GeodesicSettings(settings.Tolerance, settings.InitialStep, settings.MinStep, settings.MaxStep, settings.MaxStepFractionOfRadius,
                settings.MaxSteps, chart.MouthRadius, settings.HorizonMargin, settings.ProjectEverySteps, settings.TimeDirection);
            _charts[w] = new GeodesicTransport<MorrisThorneMetric<TProfile>, TIntegrator>(chart.Metric, inBall);
        }
        if (tabled)
        {
            _deflections = new Lazy<ThroatDeflection>[_charts.Length];
            for (int w = 0; w < _charts.Length; w++)
            {
                int wormhole = w;
                _deflections[w] = new Lazy<ThroatDeflection>(() => ThroatDeflection.Of<TProfile, TIntegrator>(in graph.Wormhole(wormhole), settings));
            }
        }
    }

    public WormholeSceneGraph<TProfile> Graph => _graph;
    public int StartUniverse { get; }
    public int CrossingBudget { get; }
    public double EscapeRadius { get; }
    /// <summary>Whether rays end as <see cref="TerminationCode.Composited"/> after their first throat (throat compositing).</summary>
    public bool Composites => _composite;
    /// <summary>Whether ball passages come from impact-parameter tables (<see cref="ThroatDeflection"/>) rather than integration.</summary>
    public bool Tabled => _deflections is not null;

    /// <summary>A ray that has entered this many mouth balls ends as <see cref="TerminationCode.MaxSteps"/> (orbits between mouths).</summary>
    public const int MaxMouthVisits = 256;

    /// <summary>Whether an object reaches into the ball of <paramref name="wormhole"/>'s mouth on <paramref name="side"/> (tabled passage only).</summary>
    public bool Occupied(int wormhole, int side) => _occupied is not null && _occupied[2 * wormhole + (side > 0 ? 0 : 1)];

    /// <summary>True: every in-ball segment is re-integrated from its start (<see cref="AtlasSegmentStart"/>); straight ones have RadiusBound 0.</summary>
    public bool CanRetrace => true;

    public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink
    {
        NoCrossings none = default;
        NoSegmentStarts<AtlasSegmentStart> starts = default;
        return Trace(start, StartUniverse, ref sink, ref none, ref starts).Transport;
    }

    public TransportResult Advance<TSink, TStarts>(RayState3 start, ref TSink sink, ref TStarts starts)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<AtlasSegmentStart>
    {
        NoCrossings none = default;
        return Trace(start, StartUniverse, ref sink, ref none, ref starts).Transport;
    }

    /// <summary>
    /// Traces a ray from <paramref name="start"/> in <paramref name="universe"/>, streaming world segments into
    /// <paramref name="sink"/> and each throat passage into <paramref name="crossings"/>.
    /// </summary>
    public AtlasResult Trace<TSink, TCrossings>(RayState3 start, int universe, ref TSink sink, ref TCrossings crossings)
        where TSink : struct, ISegmentSink where TCrossings : struct, ICrossingSink
    {
        NoSegmentStarts<AtlasSegmentStart> starts = default;
        return Trace(start, universe, ref sink, ref crossings, ref starts);
    }

    /// <summary>
    /// As <see cref="Trace{TSink, TCrossings}(RayState3, int, ref TSink, ref TCrossings)"/>, handing <paramref name="starts"/>
    /// the start state of each segment in a ball before the segment (what <see cref="Retrace{TSink}"/> re-integrates it
    /// from); the sink and the start sink may be one variable. A straight run between mouths reports none: its RadiusBound
    /// is 0, so refinement never re-integrates it, and a ray that meets no mouth pays no start-state copy per segment.
    /// </summary>
    public AtlasResult Trace<TSink, TCrossings, TStarts>(RayState3 start, int universe, ref TSink sink, ref TCrossings crossings, ref TStarts starts)
        where TSink : struct, ISegmentSink where TCrossings : struct, ICrossingSink where TStarts : struct, ISegmentStartSink<AtlasSegmentStart>
    {
        var result = new AtlasResult();
        ref TransportResult t = ref result.Transport;
        Double3 p = start.Position, d = start.Direction;
        double traveled = start.PathLength;
        bool inside = _graph.Containing(universe, p, out int wormhole, out int side);
        while (true)
        {
            if (!inside)
            {
                double escape = EscapeDistance(p, d, EscapeRadius);
                bool enters = _graph.FirstEntry(universe, p, d, escape, out wormhole, out side, out double run);
                if (!enters) run = escape;
                if (run > 0)
                {
                    Double3 q = p + d * run;
                    t.Steps++; t.Segments++;
                    // No start state: a straight run (RadiusBound 0) is never re-integrated, and a straight ray pays no copy for one.
                    bool go = sink.Accept(new RaySeg(p, q, traveled + run, 0, universe));
                    p = q; traveled += run;
                    if (!go) return Finish(ref result, TerminationCode.Stopped, p, d, traveled, universe);
                }
                if (!enters) return Finish(ref result, TerminationCode.Escaped, p, d, traveled, universe);
            }
            bool entered = !inside;
            inside = false;
            if (++result.MouthVisits > MaxMouthVisits) return Finish(ref result, TerminationCode.MaxSteps, p, d, traveled, universe);
            if (_deflections is not null && entered)
            {
                if (TabledPassage(ref result, ref sink, ref starts, ref p, ref d, ref traveled, ref universe, wormhole, side) is { } end) return end;
                continue;
            }

            WormholeChart<TProfile> chart = _graph.Wormhole(wormhole).TurnedFor(p, d, side);
            Vector4d x = chart.WorldToChart(p, side);
            Vector4d k = chart.DirectionToChart(in x, d);
            var launch = new RayState4(in x, new Vector4d(_timeDirection * k[0], k[1], k[2], k[3]));
            // RefinedFirstHitSink is handed over as both sinks: then the chart's start states go to the one copy the mouth sink holds.
            bool aliased = Unsafe.AreSame(ref Unsafe.As<TSink, byte>(ref sink), ref Unsafe.As<TStarts, byte>(ref starts));
            var placed = new MouthSink<TSink, TCrossings, TStarts>(sink, crossings, starts, aliased, in chart, wormhole, side, traveled, CrossingBudget - result.Crossings,
                new RayState3 { Position = p, Direction = d, PathLength = traveled }, t.Steps);
            GeodesicResult g = _charts[wormhole].Advance(in launch, ref placed, ref placed);
            Double3 local = chart.Metric.ToScene(in g.Final.X, out int endSide);
            // A last step that ran from one side across the throat and out of the ball reports its crossing only here.
            if (!placed.OverBudget && endSide != placed.Side) placed.Record(endSide, placed.LastStart);
            sink = placed.Inner;
            if (!aliased) starts = placed.Starts;
            crossings = placed.Crossings;
            traveled = placed.Traveled;
            result.Crossings += placed.Crossed;
            t.Steps += g.Transport.Steps; t.Segments += g.Transport.Segments; t.RejectedSteps += g.Transport.RejectedSteps;
            t.MaxConstraintDrift = Math.Max(t.MaxConstraintDrift, g.Transport.MaxConstraintDrift);
            MouthPlacement mouth = chart.Mouth(placed.Side);
            p = mouth.PointToWorld(local);
            universe = mouth.Universe;
            d = chart.DirectionToWorld(in g.Final.X, in g.Final.K, out _);
            if (placed.OverBudget) return Finish(ref result, TerminationCode.CrossingBudget, p, d, traveled, universe);
            if (g.Transport.Termination != TerminationCode.Escaped) return Finish(ref result, g.Transport.Termination, p, d, traveled, universe);
            // Compositing: what lies beyond the far mouth is read from its film by this exit direction.
            if (_composite && placed.Crossed > 0) return Finish(ref result, TerminationCode.Composited, p, d, traveled, universe);
            // Escaped from the chart means it left the ball: fly on straight in the universe of the side it left by.
        }
    }

    /// <summary>
    /// A ball visit from its table: the exit point on the ball (the entry point turned by the tabled sweep in the ray's
    /// plane) and the exit direction (outward, at the same impact parameter). Where no object reaches into the ball, the ray
    /// flies on from there (in the far universe once it passed the throat, or ends there as composited) with no segment in
    /// the ball; in a ball an object reaches into (<see cref="Occupied"/>) the path is
    /// handed on as two chords, entry to middle and middle to exit, so that curved-hit refinement re-integrates the halves
    /// whose capsule touches a surface (<see cref="Retrace{TSink}"/>), each with the bound <see cref="HalfPathBound"/>. Null
    /// when the ray flies on.
    /// </summary>
    private AtlasResult? TabledPassage<TSink, TStarts>(ref AtlasResult result, ref TSink sink, ref TStarts starts, ref Double3 p, ref Double3 d, ref double traveled,
        ref int universe, int wormhole, int side) where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<AtlasSegmentStart>
    {
        ref readonly WormholeChart<TProfile> w = ref _graph.Wormhole(wormhole);
        MouthPlacement entry = w.Mouth(side);
        Double3 local = entry.PointToLocal(p), momentum = Double3.Cross(local, entry.DirectionToLocal(d));
        double b = momentum.Length();
        ThroatDeflection table = _deflections![wormhole].Value;
        bool crosses = table.Passage(b, out double sweep, out double length);
        if (crosses && result.Crossings >= CrossingBudget) return Finish(ref result, TerminationCode.CrossingBudget, p, d, traveled, universe);
        Double3 e1 = local.Normalized();
        // A radial ray's plane is any plane through it; it sweeps nothing.
        Double3 axis = b > 1e-12 * local.Length() ? momentum / b : Double3.Cross(e1, Math.Abs(e1.X) < 0.9 ? Double3.UnitX : Double3.UnitY).Normalized();
        var e2 = Double3.Cross(axis, e1);
        (double sin, double cos) = Math.SinCos(sweep);
        Double3 outward = e1 * cos + e2 * sin;
        double radius = w.MouthRadius, sinExit = Math.Min(1, b / radius);
        Double3 exitDirection = outward * Math.Sqrt(1 - sinExit * sinExit) + Double3.Cross(axis, outward) * sinExit;
        MouthPlacement exit = w.Mouth(crosses ? -side : side);
        Double3 q = exit.PointToWorld(outward * radius);
        var entryState = new RayState3 { Position = p, Direction = d, PathLength = traveled };
        d = exit.DirectionToWorld(exitDirection);
        result.Transport.Steps++;
        // The path's least radius: the throat's for a crossing ray, the turning point r = b for one turned back (Φ ≡ 0).
        double inner = crosses ? table.Critical : b;
        double margin = SweepMargin * Math.Max(1, sweep) + 10 * table.MaxSweepError;
        if (Occupied(wormhole, side))
        {
            // Halves meet at the middle of the symmetric path: half the sweep, the least radius, half the length.
            (double sh, double ch) = Math.SinCos(0.5 * sweep);
            Double3 middle = (e1 * ch + e2 * sh) * inner;
            Double3 m = entry.PointToWorld(middle);
            double half = 0.5 * length;
            result.Transport.Segments++;
            starts.SegmentStart(new AtlasSegmentStart(AtlasSegmentKind.TabledEntryHalf, universe, wormhole, side, in entryState, traveled, default), result.Transport.Steps);
            traveled += half * entry.Scale;
            double halfBound = HalfPathBound(b, inner, radius, 0.5 * sweep, margin);
            double bound = halfBound * entry.Scale;
            if (!sink.Accept(new RaySeg(p, m, traveled, bound, universe))) return Finish(ref result, TerminationCode.Stopped, m, d, traveled, universe);
            if (crosses) result.Crossings++;
            universe = exit.Universe;
            result.Transport.Segments++;
            starts.SegmentStart(new AtlasSegmentStart(AtlasSegmentKind.TabledExitHalf, universe, wormhole, side, in entryState, traveled, default), result.Transport.Steps);
            traveled += half * exit.Scale;
            bound = Math.Min(2 * radius, halfBound + 2 * margin * radius) * exit.Scale;
            Double3 mExit = exit.PointToWorld(middle);
            bool on = sink.Accept(new RaySeg(mExit, q, traveled, bound, universe));
            p = q;
            if (!on) return Finish(ref result, TerminationCode.Stopped, p, d, traveled, universe);
            if (crosses && _composite) return Finish(ref result, TerminationCode.Composited, p, d, traveled, universe);
            return null;
        }
        // No object reaches into the ball, so nothing there can be hit: the ray moves to its exit with no segment inside.
        if (crosses) result.Crossings++;
        // Half the path in each mouth's units (the middle of the symmetric passage is where it changes sides).
        traveled += 0.5 * length * (entry.Scale + exit.Scale);
        universe = exit.Universe;
        if (crosses && _composite) return Finish(ref result, TerminationCode.Composited, q, d, traveled, universe);
        // A hit's path length is interpolated from the previous segment's end (FirstHitSink), so the ball's length must
        // end a segment before the next straight run starts: a step of 1e-9 mouth radii out of the exit mouth carries it.
        double hair = 1e-9 * exit.Scale * radius;
        p = q + d * hair;
        traveled += hair;
        result.Transport.Segments++;
        starts.SegmentStart(AtlasSegmentStart.Straight(universe, new RayState3 { Position = q, Direction = d, PathLength = traveled - hair }), result.Transport.Steps);
        return sink.Accept(new RaySeg(q, p, traveled, 0, universe)) ? null : Finish(ref result, TerminationCode.Stopped, p, d, traveled, universe);
    }

    private static AtlasResult Finish(ref AtlasResult result, TerminationCode code, Double3 p, Double3 d, double traveled, int universe)
    {
        result.Transport.Termination = code;
        result.Transport.Final = new RayState3(p, d, traveled);
        result.Transport.Universe = universe;
        result.Transport.FrequencyRatio = code == TerminationCode.Escaped ? 1 : double.NaN;
        return result;
    }

    /// <summary>Distance along unit d to the sphere |x| = R ahead (0 when already outside and leaving).</summary>
    private static double EscapeDistance(Double3 p, Double3 d, double radius)
    {
        double b = Double3.Dot(p, d), c = p.LengthSquared() - radius * radius, disc = b * b - c;
        if (!(disc > 0)) return 0;
        return Math.Max(0, -b + Math.Sqrt(disc));
    }

    /// <summary>
    /// Places a chart's segments in the world of the side each starts on (scaled lengths and bounds, that side's universe),
    /// reports throat passages and enforces the crossing budget (declining the first segment beyond it).
    /// </summary>
    private struct MouthSink<TSink, TCrossings, TStarts> : ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
        where TSink : struct, ISegmentSink where TCrossings : struct, ICrossingSink where TStarts : struct, ISegmentStartSink<AtlasSegmentStart>
    {
        public TSink Inner;
        public TCrossings Crossings;
        /// <summary>Where start states go, unless <see cref="_aliased"/>: then <see cref="Inner"/> is the start sink too.</summary>
        public TStarts Starts;
        private readonly bool _aliased;
        private readonly WormholeChart<TProfile> _chart;
        private readonly int _wormhole, _entrySide, _stepsBefore;
        private readonly RayState3 _entry;
        private double _chartTraveled;
        private GeodesicSegmentStart _previousStart;
        public GeodesicSegmentStart LastStart;
        public int Side, Left, Crossed;
        public double Traveled;
        public bool OverBudget;

        public MouthSink(TSink inner, TCrossings crossings, TStarts starts, bool aliased, in WormholeChart<TProfile> chart, int wormhole, int side, double traveled, int left,
            in RayState3 entry, int stepsBefore)
        {
            Inner = inner; Crossings = crossings; Starts = starts; _aliased = aliased; _chart = chart; _wormhole = wormhole; _entrySide = Side = side;
            Traveled = traveled; Left = left; _entry = entry; _stepsBefore = stepsBefore;
            _chartTraveled = 0; Crossed = 0; OverBudget = false; _previousStart = LastStart = default;
        }

        public void SegmentStart(in GeodesicSegmentStart start, int steps)
        {
            _previousStart = LastStart;
            LastStart = start;
            int side = start.State.X[1] < 0 ? -1 : 1;
            var atlas = new AtlasSegmentStart(AtlasSegmentKind.Chart, _chart.Mouth(side).Universe, _wormhole, _entrySide, in _entry, Traveled, in start);
            if (_aliased) Unsafe.As<TSink, TStarts>(ref Inner).SegmentStart(in atlas, _stepsBefore + steps);
            else Starts.SegmentStart(in atlas, _stepsBefore + steps);
        }

        public bool Accept(in RaySeg segment)
        {
            int side = segment.Universe == 0 ? 1 : -1;
            // The segment before this one started on the old side and ran across the throat.
            if (side != Side && !Record(side, _previousStart)) return false;
            MouthPlacement mouth = _chart.Mouth(side);
            Traveled += mouth.Scale * (segment.TraveledB - _chartTraveled);
            _chartTraveled = segment.TraveledB;
            return Inner.Accept(new RaySeg(mouth.PointToWorld(segment.A), mouth.PointToWorld(segment.B), Traveled, segment.RadiusBound * mouth.Scale, mouth.Universe));
        }

        /// <summary>
        /// A passage to <paramref name="side"/> within the step from <paramref name="straddle"/>; false (and
        /// <see cref="OverBudget"/>) when the budget is spent. The crossing point is where ℓ = 0 on that step, found by
        /// bisection over its affine length with single steps of the integrator (each as accurate as the accepted step);
        /// its path length is the start's plus the chord to it.
        /// </summary>
        public bool Record(int side, in GeodesicSegmentStart straddle)
        {
            if (Left <= 0) { OverBudget = true; return false; }
            Left--; Crossed++;
            Double3 throat = ThroatPoint(in straddle, out Double3 from0);
            MouthPlacement from = _chart.Mouth(Side), to = _chart.Mouth(side);
            double path = Traveled - from.Scale * (_chartTraveled - straddle.PathLength - (throat - from0).Length());
            Crossings.Crossed(new ThroatCrossing(_wormhole, from.Universe, to.Universe, from.PointToWorld(throat), to.PointToWorld(throat), path));
            Side = side;
            return true;
        }

        private readonly Double3 ThroatPoint(in GeodesicSegmentStart straddle, out Double3 start)
        {
            var system = new GeodesicSystem<MorrisThorneMetric<TProfile>>(_chart.Metric);
            TIntegrator integrator = default;
            start = _chart.Metric.ToScene(in straddle.State.X, out _);
            double lo = 0, hi = straddle.LambdaSpan, l0 = straddle.State.X[1];
            RayState4 at = straddle.State;
            for (int i = 0; i < 60 && hi - lo > 1e-15 * Math.Abs(straddle.LambdaSpan); i++)
            {
                double mid = 0.5 * (lo + hi);
                at = integrator.Step(ref system, in straddle.State, mid, 1, 1, out _);
                if ((at.X[1] < 0) == (l0 < 0)) lo = mid; else hi = mid;
            }
            // ℓ = 0 to the bisection's resolution: the point of the throat sphere, r = r(0), in the mouth frame.
            var x = new Vector4d(0, 0, at.X[2], at.X[3]);
            return _chart.Metric.ToScene(in x, out _);
        }
    }
}
