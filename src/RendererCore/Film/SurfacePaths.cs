using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Optics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// The light leaving a surface hit towards the ray that found it, by the hit's material: diffuse (Lambert with each
/// light's shadow ray), emissive, mirror (one reflected ray) or dielectric (both the Fresnel-reflected and the
/// refracted ray). Spawned rays go through the same transport and Pass-2 search as camera rays, so they bend in GRIN
/// fields and refract at index jumps too. The split rule is deterministic: every branch is followed to the path depth
/// limit, except branches whose weight falls below <see cref="MinBranchWeight"/>. Recursion depth is bounded by the
/// limit; nothing is allocated per ray.
/// </summary>
public sealed partial class SurfacePaths<TTransport, TStart, TGeometry>
    where TTransport : struct, IRayTransport<TStart>
    where TStart : struct
    where TGeometry : struct, IGeometryQueryProvider
{
    /// <summary>A branch carrying less than this fraction of the camera ray's power is dropped (it could change a pixel by at most this much of the brightest radiance it could see).</summary>
    public const double MinBranchWeight = 1e-3;

    private readonly SceneSnapshot _snapshot;
    private readonly TTransport _transport;
    private readonly TGeometry _geometry;
    private readonly Background _sky;
    private readonly RefinePolicy _refine;
    private readonly int _maxSegmentsPerRay, _maxDepth;
    private readonly bool _shadows;
    private readonly Double3 _toLight;
    /// <summary>The shadow ray's start direction: <see cref="_toLight"/> as <see cref="RayState3"/>'s constructor normalises it, once.</summary>
    private readonly Double3 _shadowDirection;
    private readonly LightDesc _light;
    private readonly PointLightDesc[] _points;
    /// <summary>Per material: the transport inside a dielectric filled by a field, or null.</summary>
    private readonly InteriorTracer<TGeometry>?[] _interiors;
    /// <summary>The scene camera, whose bundle neighbours follow spawned paths (<see cref="Footprints.PathTrail"/>).</summary>
    private readonly CameraModel.FilmCamera _camera;
    /// <summary>Whether paths bend in the scene's fields (<see cref="ArrivingDirection.BendsInFields{TTransport}"/>).</summary>
    private readonly bool _bends;
    /// <summary>Whether every ray of the transport is one straight segment (<see cref="StraightFlight"/>), and that flight.</summary>
    private readonly bool _fliesStraight;
    private readonly StraightFlight _flight;

    public SurfacePaths(SceneSnapshot snapshot, TTransport transport, TGeometry geometry, Background sky, RefinePolicy refine, int maxSegmentsPerRay)
    {
        _snapshot = snapshot; _transport = transport; _geometry = geometry; _sky = sky; _refine = refine;
        _maxSegmentsPerRay = maxSegmentsPerRay;
        _maxDepth = snapshot.Render.MaxPathDepth;
        _shadows = CastsShadows(snapshot);
        _toLight = -snapshot.Light.Direction.Normalized();
        _shadowDirection = new RayState3(default, _toLight).Direction;
        _light = snapshot.Light;
        _points = [.. snapshot.Light.Points];
        _camera = new CameraModel.FilmCamera(snapshot.Camera);
        _bends = ArrivingDirection.BendsInFields<TTransport>(snapshot);
        _fliesStraight = transport is IStraightFlightTransport straight && straight.TryStraightFlight(out _flight);
        _interiors = new InteriorTracer<TGeometry>?[snapshot.Materials.Count];
        for (int m = 0; m < _interiors.Length; m++)
            if (snapshot.InteriorOf(m) is { } medium) _interiors[m] = InteriorTracer<TGeometry>.For(medium, geometry);
    }

    /// <summary>The direction the hit <paramref name="search"/> found arrives in, as its material needs it (<see cref="ArrivingDirection"/>).</summary>
    public Double3 Arriving(ref RayHitSearch<TTransport, TStart, TGeometry> search)
        => ArrivingDirection.Of(_snapshot, _bends, in search.HitInfo, search.HitDirection, ref search.HitPieceState);

    /// <summary>
    /// Whether diffuse hits trace a shadow ray: in Tier-0 GRIN scenes with shadows on. A metric's, the analytic bend's
    /// and the Gordon bridge's rays start only from the camera, so their surfaces are lit unshadowed.
    /// </summary>
    public static bool CastsShadows(SceneSnapshot s) => s.Render.Shadows && s.Metric is null
        && s.Render.Transport == TransportMode.IntegratedField && s.Render.TransportModel == TransportModel.Grin;

    /// <summary>
    /// Radiance leaving hit <paramref name="h"/> back along <paramref name="direction"/> (the arriving chord), the hit being
    /// the <paramref name="depth"/>-th surface of the path (1 for a camera ray's hit); <paramref name="weight"/> is the
    /// power fraction the path carries there. <paramref name="facingNormal"/> is the shading normal facing the ray.
    /// Textures and checkers are averaged over <paramref name="footprint"/> when it is given (a camera ray's first hit);
    /// with <paramref name="origin"/> (the camera sample's trail, no turns yet) those seen through spawned rays are
    /// averaged over the footprint of the sample's bundle followed along the same path.
    /// </summary>
    public Double3 Shade(in GeometryHit h, Double3 direction, int depth, double weight, ref RefineTally tally, ref RowCounters c,
        out Double3 facingNormal, in Footprints.SurfaceFootprint footprint = default, in Footprints.PathTrail origin = default)
    {
        Footprints.PathTrail trail = origin;
        return ShadeOnPath(in h, direction, depth, weight, ref tally, ref c, out facingNormal, in footprint, ref trail);
    }

    private Double3 ShadeOnPath(in GeometryHit h, Double3 direction, int depth, double weight, ref RefineTally tally, ref RowCounters c,
        out Double3 facingNormal, in Footprints.SurfaceFootprint cameraFootprint, ref Footprints.PathTrail trail)
    {
        Double3 d = direction.Normalized();
        facingNormal = Double3.Dot(h.Normal, d) > 0 ? -h.Normal : h.Normal;
        Double3 geometric = facingNormal; // spawned rays leave on the geometric surface's side
        int instance = h.InstanceIndex;
        int material = _snapshot.Instances.MaterialIndex[instance];
        MaterialTable m = _snapshot.Materials;
        bool hasUv = false;
        (double U, double V) uv = default;
        if (h.PrimitiveId >= 0)
        {
            var mesh = _snapshot.Meshes[_snapshot.Instances.MeshId[instance]].Mesh;
            var surface = MeshSurface.At(mesh, _snapshot.Instances.LocalFromWorld[instance], h.PrimitiveId, h.U, h.V, facingNormal);
            facingNormal = surface.Normal; hasUv = surface.HasUv; uv = surface.Uv;
        }
        MaterialKind kind = m.Kind.Length > material ? m.Kind[material] : MaterialKind.Diffuse;
        Footprints.SurfaceFootprint footprint = cameraFootprint;
        if (!footprint.IsValid && trail.Count > 0 && Footprints.SurfaceFootprint.IsUsedAt(_snapshot, in h, out _))
            footprint = SpawnedSurfaceFootprint(in trail, in h);
        switch (kind)
        {
            case MaterialKind.Emissive:
                return SurfaceShading.Emission(m, material, hasUv, uv, in footprint);
            case MaterialKind.Mirror:
            {
                if (depth >= _maxDepth) { c.PathDepthLimited++; return default; }
                Double3 tint = m.BaseColor[material];
                double w = weight * Math.Max(tint.X, Math.Max(tint.Y, tint.Z));
                if (w < MinBranchWeight) return default;
                Double3 r = Interface.Reflect(d, facingNormal);
                trail.Push(instance, false);
                Double3 seen = Trace(Spawn(h.Position, geometric), r, depth, w, null, ref tally, ref c, ref trail);
                trail.Pop();
                return Double3.Mul(tint, seen);
            }
            case MaterialKind.Dielectric:
                return Dielectric(in h, d, facingNormal, material, depth, weight, ref tally, ref c, ref trail);
            default:
                return SurfaceShading.Shade(m, material, h.Position, hasUv, uv, Direct(h.Position, facingNormal, geometric, ref tally, ref c), _light.Ambient, in footprint);
        }
    }

    /// <summary>
    /// Direct irradiance at a diffuse hit from every light, each times its visibility: the directional light's shadow ray
    /// leaves along the light's direction; a point light's is launched along the chord towards it and counts the
    /// surfaces met before its closest approach to the light (docs/GEOMETRY.md "Shadows").
    /// </summary>
    private Double3 Direct(Double3 position, Double3 normal, Double3 geometric, ref RefineTally tally, ref RowCounters c)
    {
        double cos = SurfaceShading.LightCosine(_light, normal);
        double visibility = 1;
        if (_shadows && cos > 0 && _light.Intensity > 0) visibility = Lit(Spawn(position, geometric), ref tally, ref c) ? 1 : 0;
        Double3 direct = _light.Color * (_light.Intensity * cos * visibility);
        foreach (PointLightDesc p in _points)
        {
            Double3 e = SurfaceShading.PointIrradiance(p, position, normal);
            if (e == default) continue;
            if (_shadows && !PointLit(Spawn(position, geometric), p.Position, ref tally, ref c)) continue;
            direct += e;
        }
        return direct;
    }

    /// <summary>
    /// Both branches at a dielectric: outside is vacuum (n = 1, no scene field reaches a dielectric), inside the material's
    /// index, or the field bound to its interior (its n just inside the hit sets the jump, and the rays inside are carried
    /// by that field's transport); the side is told by the geometric normal (outward for primitives, counter-clockwise for
    /// meshes); directions and weights use <see cref="DielectricSurface.Normal"/>.
    /// </summary>
    private Double3 Dielectric(in GeometryHit h, Double3 d, Double3 shading, int material, int depth, double weight, ref RefineTally tally, ref RowCounters c,
        ref Footprints.PathTrail trail)
    {
        if (depth >= _maxDepth) { c.PathDepthLimited++; return default; }
        bool entering = Double3.Dot(d, h.Normal) < 0;
        Double3 geometric = entering ? h.Normal : -h.Normal;
        InteriorTracer<TGeometry>? inside = _interiors[material];
        double ior = DielectricSurface.InteriorIndex(_snapshot, material, h.Position, -h.Normal);
        double n1 = entering ? 1 : ior, n2 = entering ? ior : 1;
        Double3 facing = DielectricSurface.Normal(d, shading, geometric, n1, n2);
        bool refracts = Interface.Refract(d, facing, n1, n2, out Double3 t);
        Double3 r = Interface.Reflect(d, facing);
        double reflectance = Fresnel.Reflectance(n1, n2, -Double3.Dot(d, facing));
        Double3 radiance = default;
        // The refracted ray goes in when entering, the reflected one stays in when leaving.
        if (refracts && weight * (1 - reflectance) >= MinBranchWeight)
        {
            trail.Push(h.InstanceIndex, true);
            radiance += (1 - reflectance) * Trace(Spawn(h.Position, -geometric), t, depth, weight * (1 - reflectance), entering ? inside : null, ref tally, ref c, ref trail);
            trail.Pop();
        }
        if (weight * reflectance >= MinBranchWeight)
        {
            trail.Push(h.InstanceIndex, false);
            radiance += reflectance * Trace(Spawn(h.Position, geometric), r, depth, weight * reflectance, entering ? null : inside, ref tally, ref c, ref trail);
            trail.Pop();
        }
        return radiance;
    }

    /// <summary>
    /// Radiance arriving at <paramref name="from"/> against <paramref name="direction"/>: a spawned ray through the transport
    /// (or, inside a dielectric filled by a field, <paramref name="inside"/>'s) and Pass-2.
    /// </summary>
    private Double3 Trace(Double3 from, Double3 direction, int depth, double weight, InteriorTracer<TGeometry>? inside, ref RefineTally tally, ref RowCounters c,
        ref Footprints.PathTrail trail)
    {
        if (inside is not null)
        {
            TransportResult ri = inside.Advance(new RayState3(from, direction), _maxSegmentsPerRay, ref tally, out bool hit, out GeometryHit info,
                out Double3 hitDirection, out long candidates);
            return Arrived(in ri, hit, in info, hitDirection, candidates, depth, weight, ref tally, ref c, ref trail);
        }
        var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, SegmentCap>(
            new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally), new SegmentCap(_maxSegmentsPerRay));
        TransportResult r = _transport.Advance(new RayState3(from, direction), ref sink, ref sink);
        tally = sink.Search.Tally;
        return Arrived(in r, sink.Search.Hit, in sink.Search.HitInfo, sink.Search.Hit ? Arriving(ref sink.Search) : default, sink.Search.Candidates, depth, weight,
            ref tally, ref c, ref trail);
    }

    /// <summary>What a spawned ray brings back: the shaded surface it hit, the sky it escaped to, or nothing.</summary>
    private Double3 Arrived(in TransportResult r, bool hit, in GeometryHit info, Double3 hitDirection, long candidates, int depth, double weight,
        ref RefineTally tally, ref RowCounters c, ref Footprints.PathTrail trail)
    {
        c.SecondaryRays++;
        c.Steps += r.Steps; c.SecondarySteps += r.Steps; c.Segments += r.Segments; c.Candidates += candidates;
        double throughput = r.Throughput;
        if (hit)
            return throughput * ShadeOnPath(in info, hitDirection, depth + 1, weight * throughput, ref tally, ref c, out _, default, ref trail);
        if (r.Termination != TerminationCode.Escaped || r.Universe != 0) return default;
        if (trail.Count == 0 || !_sky.UsesFootprint) return throughput * _sky.Radiance(r.Final.Direction);
        return throughput * _sky.Radiance(r.Final.Direction, SpawnedSkyFootprint(in trail, r.Final.Direction));
    }

    /// <summary>The light's shadow ray from <paramref name="from"/>: true when it escapes without meeting a surface.</summary>
    private bool Lit(Double3 from, ref RefineTally tally, ref RowCounters c)
    {
        if (_fliesStraight)
        {
            // The transport's one segment tested directly: the same hit test and counts, without a sink or a search.
            var start = new RayState3 { Position = from, Direction = _shadowDirection };
            bool meets = StraightRayHits.Meets(in _flight, in start, in _geometry, in _refine, out int candidates);
            c.Steps++; c.SecondarySteps++; c.Segments++; c.Candidates += candidates;
            return !meets && _maxSegmentsPerRay > 1;
        }
        var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, SegmentCap>(
            new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally), new SegmentCap(_maxSegmentsPerRay));
        TransportResult r = _transport.Advance(new RayState3(from, _toLight), ref sink, ref sink);
        tally = sink.Search.Tally;
        c.Steps += r.Steps; c.SecondarySteps += r.Steps; c.Segments += r.Segments; c.Candidates += sink.Search.Candidates;
        return !sink.Search.Hit && r.Termination == TerminationCode.Escaped;
    }

    /// <summary>
    /// A point light's shadow ray from <paramref name="from"/>: launched along the chord towards <paramref name="light"/>
    /// through the transport; true when it meets no surface before its closest approach to the light. Where no field is
    /// crossed the ray is the chord and the test is exact; in a field it tests the ray launched at the light, which passes
    /// the light at a miss distance set by its bending (the exact two-point path is not solved).
    /// </summary>
    private bool PointLit(Double3 from, Double3 light, ref RefineTally tally, ref RowCounters c)
    {
        Double3 toLight = light - from;
        double distance = toLight.Length();
        if (!(distance > 0)) return true;
        var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, TowardLight>(
            new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally), new TowardLight(light, _maxSegmentsPerRay));
        TransportResult r = _transport.Advance(new RayState3(from, toLight / distance), ref sink, ref sink);
        tally = sink.Search.Tally;
        c.Steps += r.Steps; c.SecondarySteps += r.Steps; c.Segments += r.Segments; c.Candidates += sink.Search.Candidates;
        return !sink.Search.Hit || (sink.Inner.Reached && sink.Search.PathToHit > sink.Inner.PathAtLight);
    }

    private Double3 Spawn(Double3 p, Double3 side)
    {
        double offset = SpawnedRays.Offset * (1 + p.MaxAbsComponent());
        if (_refine.Enabled) offset = Math.Max(offset, 2 * _refine.Tau);
        return p + side * offset;
    }

    /// <summary>
    /// Stops a point light's shadow ray at the segment where it passes closest to the light, recording the arc length
    /// there (on the segment's chord); caps its segments like a camera ray's.
    /// </summary>
    private struct TowardLight(Double3 light, int cap) : ISegmentSink
    {
        private int _count;
        private double _traveledA;
        public bool Reached;
        public double PathAtLight;

        public bool Accept(in RaySeg segment)
        {
            Double3 chord = segment.B - segment.A;
            double length2 = chord.LengthSquared();
            double t = length2 > 0 ? Math.Clamp(Double3.Dot(light - segment.A, chord) / length2, 0, 1) : 1;
            double traveledA = _traveledA;
            _traveledA = segment.TraveledB;
            if (t < 1)
            {
                Reached = true;
                PathAtLight = traveledA + t * (segment.TraveledB - traveledA);
                return false;
            }
            return ++_count < cap;
        }
    }
}
