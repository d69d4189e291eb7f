using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity;

/// <summary>
/// Tier-2 transport: integrates a null geodesic of <typeparamref name="TMetric"/> with
/// <typeparamref name="TIntegrator"/> (adaptive when it has an error estimate) and streams one
/// <see cref="RaySeg"/> per accepted step in the scene's Euclidean embedding (<see cref="IMetricField.ToScene"/>,
/// then the metric's <see cref="MetricPlacement"/>), so geometry, broadphase and shading stay metric-agnostic. Each
/// segment knows its universe (a wormhole's far side is universe 1), and the result says what the ray ended in
/// (disk with its g, horizon, the sky of a universe with g to infinity), so the shared frame pipeline shades it.
/// </summary>
/// <remarks>
/// RadiusBound: <see cref="GeodesicEnvelope"/>, a bound on the integrator's dense output over the step (exact from
/// five samples, as the interpolants have degree ≤ 4 in θ) plus the tolerance allowance (docs/GEOMETRY.md).
/// Step sizes (adaptive methods, radius cap on): the first trial is max(metric.step, 0.1 r/|dx/dλ|), each step
/// is capped at <see cref="GeodesicSettings.MaxStepFractionOfRadius"/>·r, and after a step that moved inward
/// from r₀ to r₁ the controller's next trial is scaled by (r₁/r₀)^(5/4). Reason: for a field whose n-th
/// derivatives scale like M/r^(n+1), a fifth-order method's local error at fixed h grows like r⁻⁷, so the
/// error-optimal step grows like r^(7/6) (r^(4/3) under the relative part of the tolerance); without the
/// prediction nearly every inward step was tried too long once and rejected. Error control is unchanged:
/// the prediction only shortens trials, never accepts a step the controller would reject.
/// Radii (step cap, escape, disk) are measured in the metric's own frame, about its centre.
/// Termination: <see cref="TerminationCode.Horizon"/> when <see cref="IMetricField.IsInsideHorizon"/> (r ≤ r₊(1 + margin), capped
/// inside the photon region: <see cref="HorizonStop"/>); <see cref="TerminationCode.Escaped"/>
/// beyond the escape radius moving outward; <see cref="TerminationCode.MaxSteps"/>;
/// <see cref="TerminationCode.NumericalFailure"/> for a non-finite or blown-up state (null violation above
/// <see cref="BlownUpNullViolation"/>); <see cref="TerminationCode.Stopped"/>
/// when the sink declines a segment.
/// </remarks>
public readonly struct GeodesicTransport<TMetric, TIntegrator> : IRayTransport<GeodesicSegmentStart>
    where TMetric : struct, IMetricField
    where TIntegrator : struct, IIntegrator<RayState4>
{
    private readonly TMetric _metric;
    private readonly GeodesicSettings _settings;
    private readonly TetradLaunch _launch;
    private readonly ObserverTetrad _cameraTetrad;
    private readonly ThinDisk _disk;
    private readonly MetricPlacement _placement;

    public GeodesicTransport(TMetric metric, GeodesicSettings settings) : this(metric, settings, default, default) { }

    /// <summary>
    /// A transport that launches scene rays through an observer tetrad (when <paramref name="launch"/> is enabled;
    /// the camera origin's tetrad is built once here), stops rays on <paramref name="disk"/> (when enabled) and sits in
    /// the scene where <paramref name="placement"/> puts it (default: centre at the origin, axis +z).
    /// </summary>
    /// <exception cref="InvalidOperationException">The observer cannot exist at the camera position.</exception>
    /// <exception cref="ArgumentException">The camera position has no chart point (the origin of a spherical chart, inside a wormhole's throat).</exception>
    public GeodesicTransport(TMetric metric, GeodesicSettings settings, TetradLaunch launch, ThinDisk disk, MetricPlacement placement = default)
    {
        _metric = metric; _settings = settings; _launch = launch; _disk = disk; _placement = placement;
        _cameraTetrad = default;
        if (launch.Enabled) _cameraTetrad = TetradAt(launch.Origin);
    }

    public TMetric Metric => _metric;
    public GeodesicSettings Settings => _settings;
    public TetradLaunch Launch => _launch;
    public ThinDisk Disk => _disk;
    public MetricPlacement Placement => _placement;
    /// <summary>The observer frame at the camera origin (default when the launch is not through a tetrad).</summary>
    public ObserverTetrad CameraTetrad => _cameraTetrad;

    /// <summary>The configured observer's tetrad at a scene position (near side), aimed with the launch's axes.</summary>
    public ObserverTetrad TetradAt(Double3 scenePosition, int side = 1) =>
        ObserverTetrad.Build(in _metric, ChartMap.PointFromScene(in _metric, _placement.PointToMetric(scenePosition), side), _launch.Observer,
            _placement.VectorToMetric(_launch.Forward), _placement.VectorToMetric(_launch.Up), _launch.OrbitRadius);

    /// <summary>
    /// Launches a scene ray. With a <see cref="TetradLaunch"/>: the direction, expressed in the camera's axes, goes
    /// through the observer tetrad at the ray origin (the cached camera tetrad when the origin is the camera's).
    /// Without one (Cartesian charts only): x = (0, position), spatial k = direction, k^t solved for a null vector
    /// in the <see cref="GeodesicSettings.TimeDirection"/> sense (coordinate basis, no observer).
    /// </summary>
    /// <exception cref="NotSupportedException">No tetrad launch and the metric's chart is not Cartesian.</exception>
    public TransportResult Advance<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink =>
        AdvanceScene(start, ref sink).Transport;

    public TransportResult Advance<TSink, TStarts>(RayState3 start, ref TSink sink, ref TStarts starts)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<GeodesicSegmentStart> =>
        AdvanceScene(start, ref sink, ref starts).Transport;

    /// <summary>True: a segment is re-integrated from its chart state over its affine length.</summary>
    public bool CanRetrace => true;

    /// <summary>As <see cref="Advance{TSink}(RayState3, ref TSink)"/>, with the full geodesic result (chart state, both frequency ratios).</summary>
    public GeodesicResult AdvanceScene<TSink>(RayState3 start, ref TSink sink) where TSink : struct, ISegmentSink
    {
        NoSegmentStarts<GeodesicSegmentStart> none = default;
        return AdvanceScene(start, ref sink, ref none);
    }

    /// <summary>As <see cref="AdvanceScene{TSink}(RayState3, ref TSink)"/>, reporting each segment's start state.</summary>
    public GeodesicResult AdvanceScene<TSink, TStarts>(RayState3 start, ref TSink sink, ref TStarts starts)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<GeodesicSegmentStart>
    {
        if (!_launch.Enabled) return Run(LaunchFromScene(in start), ref sink, ref starts, start.PathLength, double.NaN);
        ObserverTetrad tetrad = start.Position.Equals(_launch.Origin) ? _cameraTetrad : TetradAt(start.Position);
        RayState4 s = LaunchThrough(in tetrad, start.Direction, out double observerFrequency);
        return Run(in s, ref sink, ref starts, start.PathLength, observerFrequency);
    }

    /// <summary>
    /// The chart state of a ray leaving the camera origin along scene direction <paramref name="direction"/> through the
    /// cached camera tetrad (<see cref="TetradLaunch"/> enabled), and its g(k, u_obs) for
    /// <see cref="Advance{TSink}(in RayState4, ref TSink, double, double)"/>: what <see cref="AdvanceScene{TSink}(RayState3, ref TSink)"/>
    /// does for a camera ray, without the tetrad construction for other origins (which can throw, so GPU kernels cannot compile it).
    /// </summary>
    public RayState4 LaunchFromCamera(Double3 direction, out double observerFrequency) =>
        LaunchThrough(in _cameraTetrad, direction, out observerFrequency);

    private RayState4 LaunchThrough(in ObserverTetrad tetrad, Double3 direction, out double observerFrequency)
    {
        var s = new RayState4(in tetrad.Position, tetrad.Momentum(_launch.ToLocal(direction), _settings.TimeDirection));
        _metric.Metric(in s.X, out Metric4 g);
        observerFrequency = g.Dot(in s.K, in tetrad.U);
        return s;
    }

    /// <summary>The chart state <see cref="Advance{TSink}(RayState3, ref TSink)"/> starts from.</summary>
    public RayState4 LaunchFromScene(in RayState3 start)
    {
        if (_metric.Chart != MetricChart.Cartesian)
            throw new NotSupportedException($"scene-ray launch needs a Cartesian chart, not {_metric.Chart}; start from a RayState4");
        Double3 p = _placement.PointToMetric(start.Position), d = _placement.VectorToMetric(start.Direction);
        var s = new RayState4(new Vector4d(0, p.X, p.Y, p.Z), new Vector4d(_settings.TimeDirection * d.Length(), d.X, d.Y, d.Z));
        new NullProjector().Project(in _metric, ref s);
        s.ConstraintDrift = 0;
        return s;
    }

    /// <summary>
    /// Advances a chart state, streaming segments; <paramref name="traveled"/> is the path length so far.
    /// <paramref name="observerFrequency"/> is g(k, u_obs) of the launching observer (NaN: an observer at
    /// infinity, g(k, ξ_t)), the reference of the result's frequency ratios.
    /// </summary>
    public GeodesicResult Advance<TSink>(in RayState4 start, ref TSink sink, double traveled = 0, double observerFrequency = double.NaN)
        where TSink : struct, ISegmentSink
    {
        NoSegmentStarts<GeodesicSegmentStart> none = default;
        return Run(in start, ref sink, ref none, traveled, observerFrequency);
    }

    /// <summary>As <see cref="Advance{TSink}(in RayState4, ref TSink, double, double)"/>, reporting each segment's start state.</summary>
    public GeodesicResult Advance<TSink, TStarts>(in RayState4 start, ref TSink sink, ref TStarts starts, double traveled = 0,
        double observerFrequency = double.NaN) where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<GeodesicSegmentStart> =>
        Run(in start, ref sink, ref starts, traveled, observerFrequency);

    private GeodesicResult Run<TSink, TStarts>(in RayState4 start, ref TSink sink, ref TStarts starts, double traveled, double observerFrequency)
        where TSink : struct, ISegmentSink where TStarts : struct, ISegmentStartSink<GeodesicSegmentStart>
    {
        TIntegrator integrator = default;
        var system = new GeodesicSystem<TMetric>(_metric);
        var controller = AdaptiveStepController.Prevalidated(_settings.MinStep, _settings.MaxStep, _settings.Tolerance, _settings.Tolerance);
        GeodesicResult result = default;
        RayState4 y = start;
        _metric.Metric(in y.X, out Metric4 g0);
        double infinityFrequency = g0.Apply(in y.K)[0]; // g(k, ξ_t) = p_t, conserved
        if (double.IsNaN(observerFrequency)) observerFrequency = infinityFrequency;
        result.InfinityFrequencyRatio = observerFrequency / infinityFrequency;
        result.DiskFrequencyRatio = double.NaN;
        bool fixedStep = !default(TIntegrator).HasErrorEstimate;
        // a: the ray's position in the metric's own frame (radii, disk plane); segments go out placed in the scene.
        Double3 a = _metric.ToScene(in y.X, out int side);
        bool radiusScaled = _settings.MaxStepFractionOfRadius > 0;
        double h = _settings.InitialStep, speed = 0;
        if (radiusScaled && !fixedStep)
        {
            // Far from the hole a tiny first trial only costs a run of growing steps: start at a tenth of r.
            speed = SceneSpeed(in y);
            if (speed > 0) h = Math.Min(_settings.MaxStep, Math.Max(h, InitialStepFractionOfRadius * Math.Max(a.Length(), 1) / speed));
        }
        int steps = 0, segments = 0;
        double drift = 0;
        TerminationCode code = TerminationCode.MaxSteps;

        if (!y.IsFinite()) code = TerminationCode.NumericalFailure;
        else if (_metric.IsInsideHorizon(in y.X, _settings.HorizonMargin)) code = TerminationCode.Horizon;
        else
            while (steps < _settings.MaxSteps)
            {
                // Flat runs skip the disk and horizon tests: metrics that report flat space have neither (Gordon media).
                if (_metric.Chart == MetricChart.Cartesian && !_disk.Enabled)
                {
                    RayState4 before = y;
                    double traveledBefore = traveled, lambdaBefore = y.Lambda;
                    if (FlatRun(ref y, ref a, ref traveled, out RaySeg straight))
                    {
                        steps++;
                        segments++;
                        integrator.Reset();
                        starts.SegmentStart(new GeodesicSegmentStart(in before, traveledBefore, y.Lambda - lambdaBefore), steps);
                        if (!sink.Accept(Placed(in straight, side))) { code = TerminationCode.Stopped; break; }
                        double rOut = straight.B.Length();
                        if (rOut >= _settings.EscapeRadius * (1 - 1e-12) && rOut > straight.A.Length()) { code = TerminationCode.Escaped; break; }
                        continue;
                    }
                }
                // A fixed-step method gets its nominal step back each time, so the radius cap can shrink it near
                // the hole without keeping it small once the ray climbs out again.
                if (fixedStep) h = _settings.InitialStep;
                if (radiusScaled && speed > 0)
                    h = Math.Min(h, Math.Max(_settings.MinStep, _settings.MaxStepFractionOfRadius * Math.Max(a.Length(), 1) / speed));
                RayState4 next = controller.Advance(ref integrator, ref system, in y, h, out AdaptiveStepReport report);
                steps++;
                h = report.NextStep;
                if (!next.IsFinite()) { code = TerminationCode.NumericalFailure; break; }

                double startTraveled = traveled;
                int startSide = side;
                if (_disk.Enabled && DiskCrossing(ref integrator, a, in next, out double theta, out RayState4 at, out double radius))
                {
                    RaySeg last = SampleSegment(ref integrator, in at, theta, a, traveled, out _, out side);
                    segments++;
                    starts.SegmentStart(new GeodesicSegmentStart(in y, startTraveled, theta * report.StepTaken), steps);
                    traveled = last.TraveledB;
                    y = at;
                    a = last.B;
                    if (!sink.Accept(Placed(in last, startSide))) { code = TerminationCode.Stopped; break; }
                    code = TerminationCode.Hit;
                    result.Transport.HitDisk = true;
                    result.Transport.DiskRadius = radius;
                    result.Transport.DiskTime = at.X[0] - start.X[0];
                    result.Transport.DiskAngularVelocity = _metric.KeplerianAngularVelocity(radius);
                    result.DiskFrequencyRatio = observerFrequency / EmitterFrequency(in at, radius);
                    break;
                }
                RaySeg segment = SampleSegment(ref integrator, in next, 1, a, traveled, out Double3 beforeEnd, out side);
                traveled = segment.TraveledB;
                if (report.StepTaken > 0) speed = (traveled - startTraveled) / report.StepTaken;
                // Kept outside the state until the end: writing it into y would break the FSAL match of the next step.
                double violation = NullDrift(in next);
                drift = Math.Max(drift, violation);
                if (!(violation <= BlownUpNullViolation)) { code = TerminationCode.NumericalFailure; break; }
                if (_settings.ProjectEverySteps > 0 && steps % _settings.ProjectEverySteps == 0)
                    new NullProjector().Project(in _metric, ref next);
                RayState4 segmentStart = y;
                y = next;
                if (radiusScaled && !fixedStep)
                {
                    // Moving inward, the error-optimal step shrinks like r^(7/6)…r^(4/3) (see remarks); the
                    // controller only sees the last step's error, so anticipate the trend instead of paying a rejection.
                    double r0 = Math.Max(a.Length(), 1), r1 = Math.Max(segment.B.Length(), 1);
                    if (r1 < r0) { double q = r1 / r0; h = Math.Max(_settings.MinStep, h * q * Math.Sqrt(Math.Sqrt(q))); }
                }
                a = segment.B;

                if (!double.IsFinite(segment.RadiusBound)) { code = TerminationCode.NumericalFailure; break; }
                segments++;
                starts.SegmentStart(new GeodesicSegmentStart(in segmentStart, startTraveled, report.StepTaken), steps);
                if (!sink.Accept(Placed(in segment, startSide))) { code = TerminationCode.Stopped; break; }
                if (_metric.IsInsideHorizon(in y.X, _settings.HorizonMargin)) { code = TerminationCode.Horizon; break; }
                double r = segment.B.Length();
                if (r >= _settings.EscapeRadius && r > beforeEnd.Length()) { code = TerminationCode.Escaped; break; }
            }

        result.Transport.Termination = code;
        result.Transport.Steps = steps;
        result.Transport.Segments = segments;
        result.Transport.RejectedSteps = controller.RejectedSteps;
        result.Transport.Final = new RayState3(_placement.PointToScene(a), _placement.VectorToScene(SceneDirection(in y)), traveled);
        result.Transport.Universe = UniverseOf(side);
        result.Transport.FrequencyRatio = result.HitDisk ? result.DiskFrequencyRatio
            : code == TerminationCode.Escaped ? result.InfinityFrequencyRatio : double.NaN;
        y.ConstraintDrift = Math.Max(y.ConstraintDrift, drift);
        result.Transport.MaxConstraintDrift = y.ConstraintDrift;
        result.Final = y;
        return result;
    }

    /// <summary>
    /// Re-integrates one segment from its start: the segment's affine length in equal pieces of one integrator step
    /// each (shorter than the accepted step, so at least as accurate), each emitted with its own bound and start state.
    /// </summary>
    public TransportResult Retrace<TSink>(in GeodesicSegmentStart from, double arcLength, double maxPieceLength, ref TSink sink)
        where TSink : struct, ISegmentSink, ISegmentStartSink<GeodesicSegmentStart>
    {
        var result = new TransportResult();
        int pieces = maxPieceLength > 0 && arcLength > maxPieceLength
            ? (int)Math.Min(MaxRetracePieces, Math.Ceiling(arcLength / maxPieceLength * (1 - 1e-12))) : 1;
        double dl = from.LambdaSpan / pieces;
        TIntegrator integrator = default;
        var system = new GeodesicSystem<TMetric>(_metric);
        RayState4 y = from.State;
        Double3 a = _metric.ToScene(in y.X, out int side);
        double traveled = from.PathLength;
        TerminationCode code = TerminationCode.Escaped;
        for (int i = 0; i < pieces; i++)
        {
            RayState4 next = integrator.Step(ref system, in y, dl, _settings.Tolerance, _settings.Tolerance, out _);
            result.Steps++;
            if (!next.IsFinite()) { code = TerminationCode.NumericalFailure; break; }
            RaySeg piece = SampleSegment(ref integrator, in next, 1, a, traveled, out _, out int endSide);
            result.Segments++;
            sink.SegmentStart(new GeodesicSegmentStart(in y, traveled, dl), result.Steps);
            bool go = sink.Accept(Placed(in piece, side));
            y = next; a = piece.B; traveled = piece.TraveledB; side = endSide;
            if (!go) { code = TerminationCode.Stopped; break; }
        }
        result.Termination = code;
        result.Final = new RayState3(_placement.PointToScene(a), _placement.VectorToScene(SceneDirection(in y)), traveled);
        result.Universe = UniverseOf(side);
        return result;
    }

    /// <summary>Retrace splits a segment into at most this many pieces (the refiner asks for ≤ 8).</summary>
    private const int MaxRetracePieces = 64;

    /// <summary>Universe of a chart side: the near side (+1) is the scene's own (0), a wormhole's far side (−1) is 1.</summary>
    public static int UniverseOf(int side) => side < 0 ? 1 : 0;

    /// <summary>A segment of the metric's own frame, placed in the scene, in the universe of the side it starts on.</summary>
    private RaySeg Placed(in RaySeg local, int startSide) =>
        new(_placement.PointToScene(local.A), _placement.PointToScene(local.B), local.TraveledB, local.RadiusBound, UniverseOf(startSide));

    /// <summary>
    /// Where the metric reports flat space ahead (<see cref="IMetricField.FlatRunLength"/>), the geodesic is the
    /// straight line x + λk with k constant: advance along it in one exact segment, to the flat region's end or the
    /// escape sphere, whichever comes first. False (state untouched) when there is no run worth taking.
    /// </summary>
    private bool FlatRun(ref RayState4 y, ref Double3 a, ref double traveled, out RaySeg segment)
    {
        segment = default;
        double run = _metric.FlatRunLength(in y.X, in y.K);
        if (!(run > 0)) return false;
        var v = new Double3(y.K[1], y.K[2], y.K[3]);
        double speed = v.Length();
        if (!(speed > 0)) return false;
        Double3 d = v / speed;
        // Exit of the escape sphere |p| = R along the line (the ray is inside it, or outside and moving in).
        double R = _settings.EscapeRadius, pd = Double3.Dot(a, d), c = Double3.Dot(a, a) - R * R, disc = pd * pd - c;
        if (disc > 0) run = Math.Min(run, -pd + Math.Sqrt(disc));
        if (!double.IsFinite(run) || run <= 1e-9 * (1 + a.Length())) return false;
        double dl = run / speed;
        y = new RayState4(Vector4d.AddScaled(in y.X, in y.K, dl), in y.K, y.Lambda + dl, y.ConstraintDrift);
        Double3 b = _metric.ToScene(in y.X, out _);
        segment = new RaySeg(a, b, traveled + run, EnvelopeBound.AbsoluteSlack * (1 + run));
        traveled += run;
        a = b;
        return true;
    }

    /// <summary>
    /// Null violation |g(k,k)|/(k^t)² beyond which a state has blown up and the ray ends as
    /// <see cref="TerminationCode.NumericalFailure"/>, before its segment is emitted or any other end is tested: its momentum is
    /// no longer light (10 % of (k^t)²), so where it goes next (a horizon, the sky, a disk) means nothing. Healthy rays stay
    /// far below: the GYOTO benchmark scene (tolerance 10⁻⁵, steps up to r) peaks at 2.9·10⁻⁴, 1.3·10⁻³ without the null
    /// projection; the bundled scenes render bit for bit as before the check. Blown-up spherical Boyer–Lindquist pole
    /// crossings reached 10²²–10⁴⁹ and ended as a horizon before it.
    /// </summary>
    public const double BlownUpNullViolation = 0.1;

    /// <summary>First trial step of adaptive methods under the radius cap: this fraction of r (or metric.step if larger).</summary>
    public const double InitialStepFractionOfRadius = 0.1;

    /// <summary>Scene length per unit affine parameter at the launch, |dx_scene/dλ|.</summary>
    private double SceneSpeed(in RayState4 s)
    {
        double speed = SceneDifference(in s, out double eps).Length() / (2 * eps);
        return double.IsFinite(speed) ? speed : 0;
    }

    private double NullDrift(in RayState4 s)
    {
        _metric.Metric(in s.X, out Metric4 g);
        return Math.Abs(g.Norm(in s.K)) / (s.K[0] * s.K[0]);
    }

    /// <summary>
    /// Where the step from scene point <paramref name="a"/> to <paramref name="end"/> crosses z = 0 inside the disk:
    /// a sign change of the embedded z on the dense output, located by the Illinois (modified regula falsi) method,
    /// which keeps the bracket and converges superlinearly, stopped when the bracket is under 10⁻¹³ of the step
    /// (bisection's 60 halvings reached the same point at several times the cost), or after 60 iterations.
    /// </summary>
    private bool DiskCrossing(ref TIntegrator integrator, Double3 a, in RayState4 end, out double theta, out RayState4 at, out double radius)
    {
        theta = 1; at = end; radius = 0;
        double z0 = a.Z, z1 = _metric.ToScene(in end.X, out _).Z;
        if (!(z0 > 0 && z1 <= 0) && !(z0 < 0 && z1 >= 0)) return false;
        double lo = 0, hi = 1, zLo = z0, zHi = z1;
        int kept = 0; // which end the last update kept (−1 lo, +1 hi): Illinois halves the value of an end kept twice
        for (int i = 0; i < 60 && hi - lo > 1e-13 && zHi != 0; i++)
        {
            double mid = (lo * zHi - hi * zLo) / (zHi - zLo);
            if (!(mid > lo && mid < hi)) mid = 0.5 * (lo + hi);
            double z = _metric.ToScene(integrator.Interpolate(mid).X, out _).Z;
            if (z == 0) { lo = hi = mid; zHi = 0; break; }
            if ((z > 0) == (zLo > 0))
            {
                lo = mid; zLo = z;
                if (kept == 1) zHi *= 0.5;
                kept = 1;
            }
            else
            {
                hi = mid; zHi = z;
                if (kept == -1) zLo *= 0.5;
                kept = -1;
            }
        }
        theta = hi;
        at = theta >= 1 ? end : integrator.Interpolate(theta);
        _metric.ToScene(in at.X, out int side);
        radius = _metric.OrbitalRadius(in at.X);
        return side > 0 && _disk.Contains(radius);
    }

    /// <summary>g(k, u_em) of the Keplerian emitter at the crossing (NaN where its orbit is not timelike).</summary>
    private double EmitterFrequency(in RayState4 at, double radius)
    {
        _metric.Metric(in at.X, out Metric4 g);
        return ObserverTetrad.TryFourVelocity(in _metric, in g, in at.X, ObserverKind.Circular, radius, out Vector4d u, out _)
            ? g.Dot(in at.K, in u) : double.NaN;
    }

    /// <summary>
    /// The segment over θ ∈ [0, <paramref name="theta"/>] of the last step, sampled at five points of the dense
    /// output; its RadiusBound is <see cref="GeodesicEnvelope"/>'s, its length the samples' polyline. Cartesian charts
    /// with a dense output of the method's own order need only the scene points (the renderer's default: no sampled
    /// state is kept, which measured 3 % of the step time); the others keep the states for the chart path.
    /// </summary>
    private RaySeg SampleSegment(ref TIntegrator integrator, in RayState4 end, double theta, Double3 a, double traveled,
        out Double3 beforeEnd, out int side)
    {
        Double3 b = _metric.ToScene(in end.X, out side);
        if (_metric.Chart == MetricChart.Cartesian && integrator.HasDenseOutput)
        {
            Double3 q1 = _metric.ToScene(integrator.Interpolate(0.25 * theta).X, out _);
            Double3 q2 = _metric.ToScene(integrator.Interpolate(0.5 * theta).X, out _);
            Double3 q3 = _metric.ToScene(integrator.Interpolate(0.75 * theta).X, out _);
            double polyline = (q1 - a).Length() + (q2 - q1).Length() + (q3 - q2).Length() + (b - q3).Length();
            beforeEnd = q3;
            return new RaySeg(a, b, traveled + polyline,
                GeodesicEnvelope.CartesianRadius(ref integrator, a, q1, q2, q3, b, theta, _settings.Tolerance, polyline));
        }
        RayState4 s1 = integrator.Interpolate(0.25 * theta), s2 = integrator.Interpolate(0.5 * theta), s3 = integrator.Interpolate(0.75 * theta);
        Double3 p1 = _metric.ToScene(in s1.X, out _), p2 = _metric.ToScene(in s2.X, out _), p3 = _metric.ToScene(in s3.X, out _);
        var samples = new SegmentSamples(in s1, in s2, in s3, in end, a, p1, p2, p3, b, theta);
        double length = samples.PolylineLength();
        double radius = GeodesicEnvelope.Radius(in _metric, ref integrator, in samples, _settings.Tolerance, length);
        beforeEnd = p3;
        return new RaySeg(a, b, traveled + length, radius);
    }

    /// <summary>Unit scene direction of motion.</summary>
    private Double3 SceneDirection(in RayState4 s)
    {
        Double3 d = SceneDifference(in s, out _);
        double len = d.Length();
        return len > 0 ? d / len : default;
    }

    /// <summary>
    /// Central difference of the embedding along k: ToScene(x + εk) − ToScene(x − εk), with ε scaled to the state
    /// (zero, and ε = 0, when k has no spatial part).
    /// </summary>
    private Double3 SceneDifference(in RayState4 s, out double eps)
    {
        double kNorm = Math.Abs(s.K[1]) + Math.Abs(s.K[2]) + Math.Abs(s.K[3]);
        eps = 0;
        if (!(kNorm > 0)) return default;
        eps = 1e-6 * (1 + Math.Abs(s.X[1]) + Math.Abs(s.X[2]) + Math.Abs(s.X[3])) / kNorm;
        return _metric.ToScene(Vector4d.AddScaled(in s.X, in s.K, eps), out _) - _metric.ToScene(Vector4d.AddScaled(in s.X, in s.K, -eps), out _);
    }
}
