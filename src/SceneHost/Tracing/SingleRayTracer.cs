using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>Traces one chosen ray through a scene's fields, stopping at the first geometry hit.</summary>
public static class SingleRayTracer
{
    public static TraceReport Trace(TraceRequest request)
    {
        if (!request.From.IsFinite()) throw new UsageException("--from must be three finite numbers x,y,z.");
        if (!request.Direction.IsFinite() || request.Direction.LengthSquared() == 0)
            throw new UsageException("--dir must be a non-zero vector dx,dy,dz.");
        if (request.EscapeRadius is { } er && !(er > 0)) throw new UsageException($"--escape-radius must be positive (got {er}).");
        if (request.Tolerance is { } tol && !(tol > 0)) throw new UsageException($"--tol must be positive (got {tol}).");
        if (request.StepLength is { } st && !(st > 0)) throw new UsageException($"--step must be positive (got {st}).");
        if (request.MaxSteps is < 1) throw new UsageException($"--max-steps must be at least 1 (got {request.MaxSteps}).");

        SceneDescription scene = request.ScenePath is { } path ? SceneLoading.Load(path)
            : request.Metric is not null ? new SceneDescription { Primitives = [] }
            : throw new UsageException("trace needs a scene file, or --metric for an empty scene in a metric.");
        if (MetricOf(scene, request) is { } metric) return GeodesicTracer.Trace(scene, metric, request.From, request.Direction);
        RenderSettingsDesc r = scene.Render;
        r = r with
        {
            EscapeRadius = request.EscapeRadius ?? r.EscapeRadius,
            Integrator = request.Integrator ?? r.Integrator,
            Tolerance = request.Tolerance ?? r.Tolerance,
            StepLength = request.StepLength ?? r.StepLength,
            MaxSteps = request.MaxSteps ?? r.MaxSteps,
        };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene with { Render = r });
        var runner = new OneRay(snapshot, new RayState3(request.From, request.Direction));
        TransportSelector.Run(snapshot, runner);
        TerminationCode termination = runner.Hit is not null ? TerminationCode.Hit : runner.Result.Termination;
        return new TraceReport(runner.Result, termination, runner.Segments, runner.Hit,
            runner.Hit is { } h ? snapshot.Geometry.Paths[h.InstanceIndex] : null,
            runner.Hit is not null ? runner.PathToHit : runner.Result.Final.PathLength,
            r.Transport == TransportMode.AnalyticBend ? "AnalyticBend" : r.Integrator.ToString(), r.Tolerance);
    }

    /// <summary>The scene's metric with the request's overrides; null when neither names one.</summary>
    private static MetricDesc? MetricOf(SceneDescription scene, TraceRequest q)
    {
        MetricDesc? m = scene.Metric ?? (q.Metric is not null ? new MetricDesc() : null);
        if (m is null) return null;
        if (q.Integrator is { } i && i is not (IntegratorKind.RK4 or IntegratorKind.RKF45 or IntegratorKind.DOPRI5))
            throw new UsageException($"--integrator {i} does not integrate geodesics; use RK4, RKF45 or DOPRI5.");
        if (q.HorizonMargin is { } hm && !(hm >= 0)) throw new UsageException($"--horizon-margin must not be negative (got {hm}).");
        m = m with
        {
            Kind = q.Metric ?? m.Kind, Mass = q.Mass ?? m.Mass, Spin = q.Spin ?? m.Spin, Observer = q.Observer ?? m.Observer,
            Integrator = q.Integrator ?? m.Integrator, Tolerance = q.Tolerance ?? m.Tolerance, Step = q.StepLength ?? m.Step,
            MaxSteps = q.MaxSteps ?? m.MaxSteps, EscapeRadius = q.EscapeRadius ?? m.EscapeRadius, HorizonMargin = q.HorizonMargin ?? m.HorizonMargin,
        };
        if (!(m.Mass > 0)) throw new UsageException($"--mass must be positive (got {m.Mass}).");
        if (Math.Abs(m.Spin) > m.Mass) throw new UsageException($"--spin {m.Spin} exceeds the mass {m.Mass}; use |spin| ≤ mass.");
        return m;
    }

    private sealed class OneRay : ITransportConsumer
    {
        private readonly SceneSnapshot _snapshot;
        private readonly RayState3 _start;
        public TransportResult Result;
        public readonly List<RaySeg> Segments = new();
        public GeometryHit? Hit;
        public double PathToHit;

        public OneRay(SceneSnapshot snapshot, RayState3 start) { _snapshot = snapshot; _start = start; }

        public void Run<TTransport>(TTransport transport) where TTransport : struct, IRayTransport
        {
            var sink = new FirstHitSink<BVHGeometryQueryProvider, SegmentListSink>(new BVHGeometryQueryProvider(_snapshot), new SegmentListSink(Segments));
            Result = transport.Advance(_start, ref sink);
            if (sink.Hit) { Hit = sink.HitInfo; PathToHit = sink.PathToHit; }
        }
    }

}
