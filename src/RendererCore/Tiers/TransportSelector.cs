using System;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Disk;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.AnalyticBend;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Tiers;

/// <summary>
/// Maps runtime settings (transport mode, integrator, cached grid or analytic field; or, for a scene with a
/// metric, metric × integrator) to one concrete, fully specialised transport type — the only switch, made once
/// per frame rather than per step.
/// </summary>
public static class TransportSelector
{
    /// <summary>
    /// The scene's transport: <see cref="GeodesicTransport{TMetric, TIntegrator}"/> (launching through the
    /// camera observer's tetrad, stopping on the thin disk) when <paramref name="metric"/> is set, the Tier-0/1
    /// choice otherwise. The rest of the pipeline (Pass-1/Pass-2, geometry, shading, background by final
    /// direction) is the same for both.
    /// </summary>
    public static void Run<TConsumer>(SceneSnapshot snapshot, MetricDesc? metric, TConsumer consumer) where TConsumer : ITransportConsumer
    {
        if (snapshot.Atlas is not null)
        {
            // Several universes: straight flight between mouths, the wormholes' charts inside them.
            if (metric is not null) throw new MetricSetupException("a scene with an atlas of universes cannot also have a metric: its light is curved only inside wormhole mouths; remove 'metric'");
            Relativity.Wormholes.AtlasTransportSelector.Run(snapshot, consumer);
            return;
        }
        if (metric is null) Run(snapshot, TransportSettings.From(snapshot.Render), consumer);
        else RunGeodesic(metric, TetradLaunch.ForCamera(snapshot.Camera, metric.Observer, metric.OrbitRadius), new AsRayTransport<TConsumer>(consumer), snapshot);
    }

    /// <summary>The geodesic transport of <paramref name="metric"/> for a camera, with its full API.</summary>
    /// <exception cref="MetricSetupException">The observer cannot exist at the camera position, or the camera has no chart point.</exception>
    public static void RunGeodesic<TConsumer>(MetricDesc metric, CameraDesc camera, TConsumer consumer)
        where TConsumer : IGeodesicTransportConsumer =>
        RunGeodesic(metric, TetradLaunch.ForCamera(camera, metric.Observer, metric.OrbitRadius), consumer);

    /// <summary>
    /// Checks that <paramref name="camera"/> can see through <paramref name="metric"/> (it has a chart point, is outside
    /// the horizon, and its observer exists there) before anything is rendered.
    /// </summary>
    /// <exception cref="MetricSetupException">It cannot; the message says where and what to change.</exception>
    public static void CheckCamera(MetricDesc metric, CameraDesc camera) => RunGeodesic(metric, camera, default(NoGeodesicConsumer));

    private readonly struct NoGeodesicConsumer : IGeodesicTransportConsumer
    {
        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4> { }
    }

    /// <summary>Where the scene places the metric (its centre and spin axis).</summary>
    public static MetricPlacement PlacementOf(MetricDesc metric) => new(metric.Placement);

    /// <summary>
    /// As above with an explicit launch (single-ray traces from any position). With <paramref name="media"/>, the
    /// snapshot's enabled GRIN fields (and their medium velocities) become a Gordon medium on the metric
    /// (<see cref="CurvedGordonMetric{TBackground, TIndex, TMedium}"/>), validated first: a Cartesian chart, and a medium 4-velocity
    /// that is timelike over every support box (<see cref="CurvedGordonValidation"/>).
    /// </summary>
    /// <exception cref="SnapshotBuildException">The media cannot be placed on this metric (the message names the field).</exception>
    public static void RunGeodesic<TConsumer>(MetricDesc m, TetradLaunch launch, TConsumer consumer, SceneSnapshot? media = null)
        where TConsumer : IGeodesicTransportConsumer
    {
        GeodesicSettings s = GeodesicSettingsOf(m);
        ThinDisk disk = m.Disk is { } d ? new ThinDisk(d.InnerRadius, d.OuterRadius) : default;
        var placed = new Placed(launch, disk, PlacementOf(m), media is not null && HasMedia(media) ? media : null);
        switch (m.Kind)
        {
            case MetricKind.Minkowski: WithMedia(new MinkowskiMetric(), m, s, placed, consumer); break;
            case MetricKind.Schwarzschild: WithMedia(KerrSchildMetric.Schwarzschild(m.Mass), m, s, placed, consumer); break;
            case MetricKind.Kerr: WithMedia(new KerrSchildMetric(m.Mass, m.Spin), m, s, placed, consumer); break;
            // Boyer–Lindquist t, r, θ, φ with Cartesian spatial axes: regular on the spin axis, where spherical BL blows up.
            case MetricKind.KerrBL: WithMedia(new CartesianBoyerLindquistKerrMetric(m.Mass, m.Spin), m, s, placed, consumer); break;
            case MetricKind.Ellis:
                WithMedia(new MorrisThorneMetric<EllisProfile>(new EllisProfile(m.ThroatRadius)), m, s, placed, consumer);
                break;
            case MetricKind.Interstellar:
                WithMedia(new MorrisThorneMetric<InterstellarProfile>(new InterstellarProfile(m.Rho, m.HalfLength, m.LensingMass)),
                    m, s, placed, consumer);
                break;
            case MetricKind.Expression:
                WithMedia(new ExpressionMetric(m.Components ?? throw new ArgumentException("an Expression metric needs 10 components"),
                    m.HorizonRadius), m, s, placed, consumer);
                break;
            default: throw new ArgumentOutOfRangeException(nameof(m), m.Kind, "Unknown metric.");
        }
    }

    /// <summary>Per-frame geodesic settings of a metric description (step bounds: 10⁻¹⁰ … 10³, ≤ 10 % of r per step).</summary>
    public static GeodesicSettings GeodesicSettingsOf(MetricDesc m) =>
        new(tolerance: m.Tolerance, initialStep: m.Step, minStep: 1e-10, maxStep: Math.Max(1e3, m.Step), maxStepFractionOfRadius: m.MaxStepFraction, maxSteps: m.MaxSteps,
            escapeRadius: m.EscapeRadius, horizonMargin: m.HorizonMargin, projectEverySteps: m.ProjectEverySteps);

    /// <summary>The launch, disk, placement and media shared by every metric × integrator instantiation.</summary>
    private readonly record struct Placed(TetradLaunch Launch, ThinDisk Disk, MetricPlacement Placement, SceneSnapshot? Media);

    /// <summary>Whether a snapshot has a field that takes part (a medium for the metric).</summary>
    public static bool HasMedia(SceneSnapshot snapshot)
    {
        for (int i = 0; i < snapshot.Fields.Count; i++)
            if ((snapshot.Fields.Flags[i] & FieldFlags.Disabled) == 0) return true;
        return false;
    }

    /// <summary>The background metric alone, or with the scene's media on it.</summary>
    private static void WithMedia<TMetric, TConsumer>(TMetric metric, MetricDesc m, GeodesicSettings s, Placed p, TConsumer c)
        where TMetric : struct, IMetricField where TConsumer : IGeodesicTransportConsumer
    {
        if (p.Media is not { } media) { WithGeodesicIntegrator(metric, m, s, p, c); return; }
        GordonMedium.RefuseIndexJumps(media.Fields, media.FieldSystem, s.Tolerance);
        MediumVelocityField velocity = GordonMedium.From(media.FieldSources, media.FieldSystem).Velocity;
        CurvedGordonValidation.Validate(in metric, media, velocity, p.Placement.SceneFromMetric);
        CurvedGordonMedia.Run(metric, media, velocity, p.Placement.SceneFromMetric, new OnMedia<TConsumer>(m, s, p, c));
    }

    /// <summary>Hands the media metric on to the integrator choice.</summary>
    private readonly struct OnMedia<TConsumer>(MetricDesc m, GeodesicSettings s, Placed p, TConsumer c) : ICurvedGordonConsumer
        where TConsumer : IGeodesicTransportConsumer
    {
        public void Run<TBackground, TIndex>(CurvedGordonMetric<TBackground, TIndex, CurvedMedium> metric)
            where TBackground : struct, IMetricField where TIndex : struct, IRefractiveIndexField =>
            WithGeodesicIntegrator(metric, m, s, p, c);
    }

    private static void WithGeodesicIntegrator<TMetric, TConsumer>(TMetric metric, MetricDesc m, GeodesicSettings s, Placed p, TConsumer c)
        where TMetric : struct, IMetricField where TConsumer : IGeodesicTransportConsumer
    {
        switch (m.Integrator)
        {
            case IntegratorKind.RK4: c.Run(Build<TMetric, RungeKutta4<RayState4>>(metric, m, s, p)); break;
            case IntegratorKind.RKF45: c.Run(Build<TMetric, RungeKuttaFehlberg45<RayState4>>(metric, m, s, p)); break;
            case IntegratorKind.DOPRI5: c.Run(Build<TMetric, DormandPrince5<RayState4>>(metric, m, s, p)); break;
            case IntegratorKind.ImplicitMidpoint:
                throw new ArgumentOutOfRangeException(nameof(m), m.Integrator,
                    "ImplicitMidpoint is symplectic only on the Hamiltonian form (HamiltonianGeodesicSystem, canonical p_μ); " +
                    "the geodesic transport integrates the tangent form — use RK4, RKF45 or DOPRI5 for rendering.");
            default: throw new ArgumentOutOfRangeException(nameof(m), m.Integrator, "Geodesics use RK4, RKF45 or DOPRI5.");
        }
    }

    /// <summary>
    /// The transport, with the camera checked first: a camera that has no chart point, sits inside the horizon or cannot
    /// carry the chosen observer is a <see cref="MetricSetupException"/> saying where and what to change.
    /// </summary>
    private static GeodesicTransport<TMetric, TIntegrator> Build<TMetric, TIntegrator>(TMetric metric, MetricDesc m, GeodesicSettings s, Placed p)
        where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
    {
        if (!p.Launch.Enabled) return new GeodesicTransport<TMetric, TIntegrator>(metric, s, p.Launch, p.Disk, p.Placement);
        Double3 o = p.Launch.Origin;
        string camera = string.Create(System.Globalization.CultureInfo.InvariantCulture, $"the camera at ({o.X:G6}, {o.Y:G6}, {o.Z:G6})");
        Double3 local = p.Placement.PointToMetric(o);
        Vector4d x;
        try { x = ChartMap.PointFromScene(in metric, local); }
        catch (ArgumentException e)
        {
            throw new MetricSetupException($"{camera} has no point in the {m.Kind} metric's chart: {e.Message}; move the camera away from the metric's centre", e);
        }
        if (metric.Chart != MetricChart.Cartesian && local.X * local.X + local.Y * local.Y <= 1e-24 * local.LengthSquared())
            throw new MetricSetupException($"{camera} lies on the spin axis of the {m.Kind} metric, where its spherical chart has no observer frame; "
                + "move the camera off the axis");
        if (metric.IsInsideHorizon(in x, s.HorizonMargin))
            throw new MetricSetupException($"{camera} is inside the {m.Kind} horizon (r ≤ r₊(1 + horizonMargin), r₊ = {metric.HorizonRadius:G6}): "
                + "no light reaches it from outside; move the camera out");
        try { return new GeodesicTransport<TMetric, TIntegrator>(metric, s, p.Launch, p.Disk, p.Placement); }
        catch (InvalidOperationException e)
        {
            throw new MetricSetupException($"{camera} cannot carry a {m.Observer} observer in the {m.Kind} metric: {e.Message}; "
                + "move the camera, or set metric.observer.kind to an observer that exists there (static, zamo, circular)", e);
        }
    }

    /// <summary>Hands a geodesic transport to a Tier-0 consumer as a plain <see cref="IRayTransport"/>.</summary>
    private readonly struct AsRayTransport<TConsumer>(TConsumer inner) : IGeodesicTransportConsumer where TConsumer : ITransportConsumer
    {
        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4> =>
            inner.Run<GeodesicTransport<TMetric, TIntegrator>, GeodesicSegmentStart>(transport);
    }

    /// <summary>The snapshot's own transport: geodesic when it carries a metric, Tier 0/1 otherwise.</summary>
    public static void Run<TConsumer>(SceneSnapshot snapshot, TConsumer consumer) where TConsumer : ITransportConsumer =>
        Run(snapshot, snapshot.Metric, consumer);

    public static void Run<TConsumer>(SceneSnapshot snapshot, TransportSettings settings, TConsumer consumer)
        where TConsumer : ITransportConsumer
    {
        RenderSettingsDesc r = snapshot.Render;
        if (r.Transport == TransportMode.AnalyticBend)
        {
            consumer.Run<AnalyticBendTransport, RayState3>(new AnalyticBendTransport(r.BendBeta, r.BendGamma, r.BendScale, FieldCentroid(snapshot), settings));
            return;
        }
        if (r.TransportModel == TransportModel.GordonGeodesic)
        {
            // The medium's velocities come from the authored fields (validated: |v| < 1, n ≥ 1 unless opted out).
            GordonMedium.RefuseIndexJumps(snapshot.Fields, snapshot.FieldSystem, r.Tolerance);
            GordonTransportSelector.Run(snapshot, GordonMedium.From(snapshot.FieldSources, snapshot.FieldSystem), consumer);
            return;
        }
        var volumes = FieldVolumes.Of(snapshot);
        if (snapshot.FieldGrid is { } grid) WithIntegrator(grid.AsField(), settings, volumes, consumer);
        else WithIntegrator(snapshot.FieldSystem, settings, volumes, consumer);
    }

    private static void WithIntegrator<TField, TConsumer>(TField field, TransportSettings s, FieldVolumes v, TConsumer c)
        where TField : struct, IIndexJumpField where TConsumer : ITransportConsumer
    {
        switch (s.Integrator)
        {
            case IntegratorKind.Euler: c.Run<GrinRayTransport<TField, Euler<GrinState>>, RayState3>(new(field, s, v)); break;
            case IntegratorKind.Midpoint: c.Run<GrinRayTransport<TField, Midpoint<GrinState>>, RayState3>(new(field, s, v)); break;
            case IntegratorKind.RK4: c.Run<GrinRayTransport<TField, RungeKutta4<GrinState>>, RayState3>(new(field, s, v)); break;
            case IntegratorKind.RKF45: c.Run<GrinRayTransport<TField, RungeKuttaFehlberg45<GrinState>>, RayState3>(new(field, s, v)); break;
            case IntegratorKind.DOPRI5: c.Run<GrinRayTransport<TField, DormandPrince5<GrinState>>, RayState3>(new(field, s, v)); break;
            case IntegratorKind.Verlet: c.Run<GrinRayTransport<TField, StormerVerlet<GrinState>>, RayState3>(new(field, s, v)); break;
            case IntegratorKind.ImplicitMidpoint: c.Run<GrinRayTransport<TField, ImplicitMidpoint<GrinState>>, RayState3>(new(field, s, v)); break;
            default: throw new ArgumentOutOfRangeException(nameof(s), s.Integrator, "Unknown integrator.");
        }
    }

    private static Double3? FieldCentroid(SceneSnapshot snapshot)
    {
        if (snapshot.FieldRegion.IsEmpty) return null;
        Double3 sum = default;
        int n = 0;
        for (int i = 0; i < snapshot.Fields.Count; i++)
        {
            if ((snapshot.Fields.Flags[i] & FieldFlags.Disabled) != 0) continue;
            sum += snapshot.Fields.WorldFromLocal[i].T;
            n++;
        }
        return n > 0 ? sum / n : null;
    }
}
