using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Gordon;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport.AnalyticBend;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Transport;

/// <summary>Receives the concrete transport chosen for a frame (generic visitor: one instantiation per choice).</summary>
public interface ITransportConsumer
{
    void Run<TTransport>(TTransport transport) where TTransport : struct, IRayTransport;
}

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
        if (metric is null) Run(snapshot, TransportSettings.From(snapshot.Render), consumer);
        else RunGeodesic(metric, snapshot.Camera, new AsRayTransport<TConsumer>(consumer));
    }

    /// <summary>The geodesic transport of <paramref name="metric"/> for a camera, with its full API.</summary>
    /// <exception cref="InvalidOperationException">The observer cannot exist at the camera position.</exception>
    public static void RunGeodesic<TConsumer>(MetricDesc metric, CameraDesc camera, TConsumer consumer)
        where TConsumer : IGeodesicTransportConsumer =>
        RunGeodesic(metric, TetradLaunch.ForCamera(camera, metric.Observer, metric.OrbitRadius), consumer);

    /// <summary>As above with an explicit launch (single-ray traces from any position).</summary>
    public static void RunGeodesic<TConsumer>(MetricDesc m, TetradLaunch launch, TConsumer consumer)
        where TConsumer : IGeodesicTransportConsumer
    {
        GeodesicSettings s = GeodesicSettingsOf(m);
        ThinDisk disk = m.Disk is { } d ? new ThinDisk(d.InnerRadius, d.OuterRadius) : default;
        switch (m.Kind)
        {
            case MetricKind.Minkowski: WithGeodesicIntegrator(new MinkowskiMetric(), m, s, launch, disk, consumer); break;
            case MetricKind.Schwarzschild: WithGeodesicIntegrator(KerrSchildMetric.Schwarzschild(m.Mass), m, s, launch, disk, consumer); break;
            case MetricKind.Kerr: WithGeodesicIntegrator(new KerrSchildMetric(m.Mass, m.Spin), m, s, launch, disk, consumer); break;
            case MetricKind.KerrBL: WithGeodesicIntegrator(new BoyerLindquistKerrMetric(m.Mass, m.Spin), m, s, launch, disk, consumer); break;
            case MetricKind.Ellis:
                WithGeodesicIntegrator(new MorrisThorneMetric<EllisProfile>(new EllisProfile(m.ThroatRadius)), m, s, launch, disk, consumer);
                break;
            case MetricKind.Interstellar:
                WithGeodesicIntegrator(new MorrisThorneMetric<InterstellarProfile>(new InterstellarProfile(m.Rho, m.HalfLength, m.LensingMass)),
                    m, s, launch, disk, consumer);
                break;
            case MetricKind.Expression:
                WithGeodesicIntegrator(new ExpressionMetric(m.Components ?? throw new ArgumentException("an Expression metric needs 10 components"),
                    m.HorizonRadius), m, s, launch, disk, consumer);
                break;
            default: throw new ArgumentOutOfRangeException(nameof(m), m.Kind, "Unknown metric.");
        }
    }

    /// <summary>Per-frame geodesic settings of a metric description (step bounds: 10⁻¹⁰ … 10³, ≤ 10 % of r per step).</summary>
    public static GeodesicSettings GeodesicSettingsOf(MetricDesc m) =>
        new(tolerance: m.Tolerance, initialStep: m.Step, minStep: 1e-10, maxStep: Math.Max(1e3, m.Step), maxStepFractionOfRadius: m.MaxStepFraction, maxSteps: m.MaxSteps,
            escapeRadius: m.EscapeRadius, horizonMargin: m.HorizonMargin, projectEverySteps: m.ProjectEverySteps);

    private static void WithGeodesicIntegrator<TMetric, TConsumer>(TMetric metric, MetricDesc m, GeodesicSettings s, TetradLaunch launch,
        ThinDisk disk, TConsumer c) where TMetric : struct, IMetricField where TConsumer : IGeodesicTransportConsumer
    {
        switch (m.Integrator)
        {
            case IntegratorKind.RK4: c.Run(new GeodesicTransport<TMetric, RungeKutta4<RayState4>>(metric, s, launch, disk)); break;
            case IntegratorKind.RKF45: c.Run(new GeodesicTransport<TMetric, RungeKuttaFehlberg45<RayState4>>(metric, s, launch, disk)); break;
            case IntegratorKind.DOPRI5: c.Run(new GeodesicTransport<TMetric, DormandPrince5<RayState4>>(metric, s, launch, disk)); break;
            case IntegratorKind.ImplicitMidpoint:
                throw new ArgumentOutOfRangeException(nameof(m), m.Integrator,
                    "ImplicitMidpoint is symplectic only on the Hamiltonian form (HamiltonianGeodesicSystem, canonical p_μ); " +
                    "the geodesic transport integrates the tangent form — use RK4, RKF45 or DOPRI5 for rendering.");
            default: throw new ArgumentOutOfRangeException(nameof(m), m.Integrator, "Geodesics use RK4, RKF45 or DOPRI5.");
        }
    }

    /// <summary>Hands a geodesic transport to a Tier-0 consumer as a plain <see cref="IRayTransport"/>.</summary>
    private readonly struct AsRayTransport<TConsumer>(TConsumer inner) : IGeodesicTransportConsumer where TConsumer : ITransportConsumer
    {
        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4> => inner.Run(transport);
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
            consumer.Run(new AnalyticBendTransport(r.BendBeta, r.BendGamma, r.BendScale, FieldCentroid(snapshot), settings));
            return;
        }
        if (r.TransportModel == TransportModel.GordonGeodesic)
        {
            // The medium's velocities come from the authored fields (validated: |v| < 1, n ≥ 1 unless opted out).
            GordonTransportSelector.Run(snapshot, GordonMedium.From(snapshot.FieldSources, snapshot.FieldSystem), consumer);
            return;
        }
        var volumes = FieldVolumes.Of(snapshot);
        if (snapshot.FieldGrid is { } grid) WithIntegrator(grid.AsField(), settings, volumes, consumer);
        else WithIntegrator(snapshot.FieldSystem, settings, volumes, consumer);
    }

    private static void WithIntegrator<TField, TConsumer>(TField field, TransportSettings s, FieldVolumes v, TConsumer c)
        where TField : struct, IRefractiveIndexField where TConsumer : ITransportConsumer
    {
        switch (s.Integrator)
        {
            case IntegratorKind.Euler: c.Run(new GrinRayTransport<TField, Euler<GrinState>>(field, s, v)); break;
            case IntegratorKind.Midpoint: c.Run(new GrinRayTransport<TField, Midpoint<GrinState>>(field, s, v)); break;
            case IntegratorKind.RK4: c.Run(new GrinRayTransport<TField, RungeKutta4<GrinState>>(field, s, v)); break;
            case IntegratorKind.RKF45: c.Run(new GrinRayTransport<TField, RungeKuttaFehlberg45<GrinState>>(field, s, v)); break;
            case IntegratorKind.DOPRI5: c.Run(new GrinRayTransport<TField, DormandPrince5<GrinState>>(field, s, v)); break;
            case IntegratorKind.Verlet: c.Run(new GrinRayTransport<TField, StormerVerlet<GrinState>>(field, s, v)); break;
            case IntegratorKind.ImplicitMidpoint: c.Run(new GrinRayTransport<TField, ImplicitMidpoint<GrinState>>(field, s, v)); break;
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
