using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Tier-2 transport: integrates a null geodesic of <typeparamref name="TMetric"/> with
/// <typeparamref name="TIntegrator"/> (adaptive when it has an error estimate) and streams one
/// <see cref="RaySeg"/> per accepted step in the scene's Euclidean embedding (<see cref="IMetricField.ToScene"/>,
/// then the metric's <see cref="MetricPlacement"/>), so geometry, broadphase and shading stay metric-agnostic. Each
/// segment knows its universe (a wormhole's far side is universe 1), and the result says what the ray ended in
/// (disk with its g, horizon, the sky of a universe with g to infinity), so the shared frame pipeline shades it.
/// </summary>
/// <remarks>
/// The type is split by idea: this file launches rays and holds the settings; the integration loop is in
/// GeodesicTransport.Integration.cs, segment sampling, bounds and retracing in GeodesicTransport.Segments.cs, the disk
/// crossing in GeodesicTransport.Disk.cs.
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
public readonly partial struct GeodesicTransport<TMetric, TIntegrator> : IRayTransport<GeodesicSegmentStart>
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
        return LaunchCartesian(in start);
    }

    /// <summary>
    /// <see cref="LaunchFromScene"/> without its chart check (which throws, so GPU kernels cannot compile it): the caller
    /// guarantees a Cartesian chart and no tetrad launch.
    /// </summary>
    public RayState4 LaunchCartesian(in RayState3 start)
    {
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

    /// <summary>Universe of a chart side: the near side (+1) is the scene's own (0), a wormhole's far side (−1) is 1.</summary>
    public static int UniverseOf(int side) => side < 0 ? 1 : 0;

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
}
