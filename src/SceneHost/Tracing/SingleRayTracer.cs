using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>Traces one chosen ray through a scene's fields, stopping at the first geometry hit.</summary>
public static class SingleRayTracer
{
    public static TraceReport Trace(TraceRequest request) => SceneFile.EntityLocator.Located(request.ScenePath, () => TraceUnlocated(request));

    /// <summary>
    /// <paramref name="d"/> as a unit vector, however large or small its components: divided by its largest component
    /// first, so |d|² neither overflows (1e308, 1e308, 0) nor underflows (1e-200, 0, 0) before the square root.
    /// </summary>
    internal static Double3 UnitDirection(Double3 d)
    {
        double scale = Math.Max(Math.Abs(d.X), Math.Max(Math.Abs(d.Y), Math.Abs(d.Z)));
        // Component by component: 1/scale itself overflows for a subnormal scale.
        return new Double3(d.X / scale, d.Y / scale, d.Z / scale).Normalized();
    }

    private static TraceReport TraceUnlocated(TraceRequest request)
    {
        if (!request.From.IsFinite()) throw new UsageException("--from must be three finite numbers x,y,z.");
        if (!request.Direction.IsFinite() || request.Direction == default)
            throw new UsageException("--dir must be a non-zero vector dx,dy,dz.");
        Double3 direction = UnitDirection(request.Direction);

        SceneDescription scene = request.ScenePath is { } path ? SceneLoading.Load(path, request.Confine)
            : request.Metric is not null ? new SceneDescription { Primitives = [] }
            : throw new UsageException("trace needs a scene file, or --metric for an empty scene in a metric.");
        // A metric checks the shared settings by its own parameter rules (MetricOverrides); a GRIN trace here.
        if (MetricOverrides.Resolve(scene.Metric, request) is { } metric) return GeodesicTracer.Trace(scene, metric, request.From, direction);
        if (scene.Atlas is not null)
        {
            if (request.EscapeRadius is not null || request.Integrator is not null || request.Tolerance is not null || request.StepLength is not null || request.MaxSteps is not null)
                throw new UsageException("--escape-radius, --integrator, --tol, --step and --max-steps do not apply to a scene with an \"atlas\" (light is straight between the mouths and DOPRI5 inside them): set atlas.escapeRadius and atlas.tolerance in the scene file instead, and drop these options.");
            return AtlasTracer.Trace(SnapshotBuilder.Build(scene), new RayState3(request.From, direction));
        }
        if (request.EscapeRadius is { } er && !(er > 0)) throw new UsageException($"--escape-radius must be positive (got {er}).");
        if (request.Tolerance is { } tol && !(tol > 0)) throw new UsageException($"--tol must be positive (got {tol}).");
        if (request.Tolerance is { } tiny && tiny < RendererCore.Config.ConfigResolver.SmallestTolerance)
            throw new UsageException(System.FormattableString.Invariant(
                $"--tol {tiny:g} is below {RendererCore.Config.ConfigResolver.SmallestTolerance:g}, the smallest error double precision resolves; use a tolerance from {RendererCore.Config.ConfigResolver.SmallestTolerance:g} up (1e-6 to 1e-10 is typical)."));
        if (request.StepLength is { } st && !(st > 0)) throw new UsageException($"--step must be positive (got {st}).");
        if (request.MaxSteps is < 1) throw new UsageException($"--max-steps must be at least 1 (got {request.MaxSteps}).");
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
        var runner = new OneRay(snapshot, new RayState3(request.From, direction));
        TransportSelector.Run(snapshot, runner);
        var segments = new List<RaySeg>(runner.Segments);
        var interfaces = new List<TraceInterfaceEvent>(runner.Interfaces);
        double weight = runner.Result.Throughput;
        int steps = runner.Result.Steps, depth = 1;
        TerminationCode? cut = null;
        // Through mirrors and dielectrics the ray goes on along the branch the renderer's first split would follow:
        // the refracted ray where there is one, the reflected ray under total internal reflection and at mirrors.
        while (runner.Hit is { } hit && SurfaceBranch.Follow(snapshot, hit, runner.HitDirection, out RayState3 next, out TraceInterfaceEvent e, segments.Count - 1, runner.PathToHit,
            out SceneSnapshot medium))
        {
            if (depth >= r.MaxPathDepth) { cut = TerminationCode.PathDepth; break; }
            interfaces.Add(e);
            weight *= e.FollowedWeight;
            int offset = segments.Count;
            // Inside a dielectric filled by a field, the field's own transport (the medium snapshot) carries the ray. The
            // spawned ray starts its chain at path length 0, as the renderer's do (Pass-2 measures a segment's arc length
            // from the chain's start), and its path lengths are shifted onto the whole path's afterwards.
            double before = next.PathLength;
            runner = new OneRay(medium, new RayState3(next.Position, next.Direction), interior: !ReferenceEquals(medium, snapshot));
            TransportSelector.Run(medium, runner);
            runner.ShiftPathLength(before);
            segments.AddRange(runner.Segments);
            foreach (var later in runner.Interfaces) interfaces.Add(later with { Segment = later.Segment + offset });
            weight *= runner.Result.Throughput;
            steps += runner.Result.Steps;
            depth++;
        }
        TransportResult transport = runner.Result;
        transport.Steps = steps;
        transport.Segments = segments.Count;
        transport.InterfaceLoss = 1 - weight;
        TerminationCode termination = cut ?? (runner.Hit is not null ? TerminationCode.Hit : runner.Result.Termination);
        return new TraceReport(transport, termination, segments, runner.Hit,
            runner.Hit is { } h ? snapshot.Geometry.Paths[h.InstanceIndex] : null,
            runner.Hit is not null ? runner.PathToHit : runner.Result.Final.PathLength,
            r.Transport == TransportMode.AnalyticBend ? "AnalyticBend"
            // The Gordon bridge integrates with DOPRI5 whatever the scene's Tier-0 integrator (GordonTransportSelector).
            : r.TransportModel == TransportModel.GordonGeodesic ? nameof(RendererCore.Integrators.IntegratorKind.DOPRI5) : r.Integrator.ToString(), r.Tolerance)
        { Interfaces = interfaces };
    }

    private sealed class OneRay : ITransportConsumer
    {
        private readonly SceneSnapshot _snapshot;
        private readonly RayState3 _start;
        public TransportResult Result;
        public readonly List<RaySeg> Segments = new();
        public GeometryHit? Hit;
        public double PathToHit;
        public Double3 HitDirection;
        public IReadOnlyList<TraceInterfaceEvent> Interfaces = [];

        private readonly bool _interior;

        public OneRay(SceneSnapshot snapshot, RayState3 start, bool interior = false) { _snapshot = snapshot; _start = start; _interior = interior; }

        /// <summary>Adds <paramref name="s"/> to every path length this ray reported (it started at 0 instead of <paramref name="s"/>).</summary>
        public void ShiftPathLength(double s)
        {
            for (int i = 0; i < Segments.Count; i++) { RaySeg g = Segments[i]; g.TraveledB += s; Segments[i] = g; }
            Interfaces = [.. System.Linq.Enumerable.Select(Interfaces, e => e with { PathLength = e.PathLength + s })];
            PathToHit += s;
            Result.Final.PathLength += s;
        }

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct
        {
            // Geometry as the renderer tests it, curved-hit refinement included (with one pixel's budget).
            var policy = RefinePolicy.Of(_snapshot, transport.CanRetrace);
            var sink = new InterfaceEventSink<TStart, RefinedFirstHitSink<TTransport, TStart, BVHGeometryQueryProvider, SegmentListSink>>(new(
                new(transport, new BVHGeometryQueryProvider(_snapshot), policy, policy.SingleRay), new SegmentListSink(Segments)));
            Result = transport.Advance(_start, ref sink, ref sink);
            if (sink.Inner.Search.Hit)
            {
                Hit = sink.Inner.Search.HitInfo; PathToHit = sink.Inner.Search.PathToHit; HitDirection = sink.Inner.Search.HitDirection;
                // Inside a field-filled glass the surface refracts the path's tangent, as the renderer's interior tracer does.
                if (_interior && sink.Inner.Search.HitPieceState is RayState3 pieceStart)
                    HitDirection = RendererCore.Film.DielectricSurface.ArrivingTangent(_snapshot.FieldSystem, pieceStart, Hit.Value.Position);
                // Outside, a mirror or glass in the scene's own fields turns the tangent too, as in the renderer.
                else if (!_interior)
                    HitDirection = RendererCore.Film.ArrivingDirection.Of(_snapshot, RendererCore.Film.ArrivingDirection.BendsInFields<TTransport>(_snapshot),
                        Hit.Value, HitDirection, ref sink.Inner.Search.HitPieceState);
            }
            Interfaces = sink.Events(Segments, Result.InterfaceLoss);
        }
    }

}
