using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// One null geodesic through a metric scene: the observer of the metric description sits at the request's
/// origin, and the request's direction is read in that observer's local frame, whose axes are the
/// orthonormalisation (<see cref="ObserverTetrad"/>) of the scene's +z, +y, +x at the origin, in that order
/// (so in flat space the direction is the plain scene direction). Geometry hits stop the ray as in Tier 0.
/// </summary>
public static class GeodesicTracer
{
    public static TraceReport Trace(SceneDescription scene, MetricDesc metric, Double3 from, Double3 direction)
    {
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        // right = forward × up, as ObserverTetrad builds it (see ToTetradAxes).
        var launch = new TetradLaunch(metric.Observer, metric.OrbitRadius, from, -Double3.UnitX, Double3.UnitY, Double3.UnitZ);
        var runner = new OneGeodesic(snapshot, from, direction);
        try { TransportSelector.RunGeodesic(metric, launch, runner, snapshot); }
        catch (MetricSetupException e) { throw new UsageException(e.Message); }
        catch (ArgumentException e) { throw new UsageException(e.Message); }
        GeodesicResult g = runner.Result;
        TerminationCode termination = runner.Hit is not null ? TerminationCode.Hit : g.Transport.Termination;
        var info = new GeodesicTraceInfo(metric.Kind.ToString(), runner.Chart, g.Side, g.Final.X, g.Final.K, runner.Initial, runner.FinalIntegrals,
            g.Final.ConstraintDrift, g.HitDisk, g.DiskRadius, g.DiskFrequencyRatio, g.InfinityFrequencyRatio, metric.Observer)
        { Settings = metric };
        return new TraceReport(g.Transport, termination, runner.Segments, runner.Hit,
            runner.Hit is { } h ? snapshot.Geometry.Paths[h.InstanceIndex] : null,
            runner.Hit is not null ? runner.PathToHit : g.Transport.Final.PathLength, metric.Integrator.ToString(), metric.Tolerance)
        { Geodesic = info };
    }

    /// <summary>E, L_z, g(k,k) in any chart, plus Carter's Q for the Kerr charts.</summary>
    public static FirstIntegrals IntegralsOf<TMetric>(in TMetric metric, in RayState4 s) where TMetric : struct, IMetricField
    {
        if (metric is KerrSchildMetric ks) return FirstIntegrals.OfKerr(in ks, in s);
        if (metric is BoyerLindquistKerrMetric bl) return FirstIntegrals.OfKerr(in bl, in s);
        if (metric is CartesianBoyerLindquistKerrMetric cbl) return FirstIntegrals.OfKerr(in cbl, in s);
        return FirstIntegrals.Of(in metric, in s);
    }

    /// <summary>
    /// The integrals of the physical, future-directed photon: a ray traced back from the camera (time direction −1)
    /// has k = −k_phys, so E and L_z flip sign (Q and g(k,k) are quadratic).
    /// </summary>
    private static FirstIntegrals Physical(FirstIntegrals f, int timeDirection) =>
        timeDirection > 0 ? f : new FirstIntegrals(-f.Energy, -f.AngularMomentumZ, f.Carter, f.NullNorm);

    /// <summary>
    /// The tetrad's third axis is forward × up = (+z) × (+y), the orthonormalised scene −x (the triple +z, +y, +x is
    /// left-handed, unlike a camera's −z, +y, +x), so the x component changes sign on the way in.
    /// </summary>
    private static Double3 ToTetradAxes(Double3 scene) => new(-scene.X, scene.Y, scene.Z);

    private sealed class OneGeodesic(SceneSnapshot snapshot, Double3 from, Double3 direction) : IGeodesicTransportConsumer
    {
        public GeodesicResult Result;
        public FirstIntegrals Initial, FinalIntegrals;
        public MetricChart Chart;
        public readonly List<RaySeg> Segments = new();
        public GeometryHit? Hit;
        public double PathToHit;

        public void Run<TMetric, TIntegrator>(GeodesicTransport<TMetric, TIntegrator> transport)
            where TMetric : struct, IMetricField where TIntegrator : struct, IIntegrator<RayState4>
        {
            TMetric metric = transport.Metric;
            Chart = metric.Chart;
            ObserverTetrad tetrad = transport.TetradAt(from);
            var start = new RayState4(in tetrad.Position, tetrad.Momentum(ToTetradAxes(direction), transport.Settings.TimeDirection));
            metric.Metric(in start.X, out Metric4 g);
            Initial = Physical(IntegralsOf(in metric, in start), transport.Settings.TimeDirection);
            // Geometry as the renderer tests it (its universe only, curved-hit refinement); far-side segments are still recorded.
            var policy = RefinePolicy.Of(snapshot, transport.CanRetrace);
            var sink = new RefinedFirstHitSink<GeodesicTransport<TMetric, TIntegrator>, GeodesicSegmentStart, BVHGeometryQueryProvider, SegmentListSink>(
                new(transport, new BVHGeometryQueryProvider(snapshot), policy, policy.SingleRay), new SegmentListSink(Segments));
            Result = transport.Advance(in start, ref sink, ref sink, 0, g.Dot(in start.K, in tetrad.U));
            FinalIntegrals = Physical(IntegralsOf(in metric, in Result.Final), transport.Settings.TimeDirection);
            if (sink.Search.Hit) { Hit = sink.Search.HitInfo; PathToHit = sink.Search.PathToHit; }
        }
    }
}
