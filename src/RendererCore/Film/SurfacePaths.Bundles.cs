using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film.Footprints;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Optics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Footprints where spawned rays arrive: the camera sample's two bundle neighbours are followed along the same path
/// (<see cref="PathTrail"/>), each meeting the path's surfaces at its own hit and turning there by the same rule with
/// its own normal (mirror reflection, or the Fresnel branch the path took through a dielectric), so curved glass
/// focuses the bundle as it focuses the centre ray, with no normal derivative needed. A neighbour that meets another
/// surface, or cannot refract where the centre did, is replaced by the one on the other side; where neither fits, the
/// lookup reads the centre. Forward differences of where the neighbours end give the footprint, as for camera rays
/// (<see cref="RayBundle"/>).
/// </summary>
public sealed partial class SurfacePaths<TTransport, TStart, TGeometry>
{
    /// <summary>Footprint on <paramref name="h"/>, reached along <paramref name="trail"/> (none where the bundle cannot follow it).</summary>
    private SurfaceFootprint SpawnedSurfaceFootprint(in PathTrail trail, in GeometryHit h)
    {
        if (!trail.CanFollow || trail.Count == 0) return default;
        if (!SurfaceAxis(in trail, 1, 0, in h, out Double3 dx) || !SurfaceAxis(in trail, 0, 1, in h, out Double3 dy)) return default;
        var f = new SurfaceFootprint(dx, dy, trail.Scale);
        if (h.PrimitiveId < 0) return f;
        var mesh = _snapshot.Meshes[_snapshot.Instances.MeshId[h.InstanceIndex]].Mesh;
        return f.WithMeshUv(mesh, _snapshot.Instances.LocalFromWorld[h.InstanceIndex], h.PrimitiveId);
    }

    /// <summary>Sky footprint of a spawned ray that escaped along <paramref name="end"/> at the end of <paramref name="trail"/>.</summary>
    private SkyFootprint SpawnedSkyFootprint(in PathTrail trail, Double3 end)
    {
        if (!trail.CanFollow || trail.Count == 0) return default;
        if (!_camera.TryGenerateRay(trail.FilmX, trail.FilmY, trail.LensU, trail.LensV, out RayState3 centre)) return default;
        Double3 launch = centre.Direction.Normalized();
        end = end.Normalized();
        if (!SkyAxis(in trail, 1, 0, launch, end, out Double3 lx, out Double3 dx) || !SkyAxis(in trail, 0, 1, launch, end, out Double3 ly, out Double3 dy))
            return default;
        double camera = Double3.Cross(lx, ly).Length(), sky = Double3.Cross(dx, dy).Length();
        return camera > 0 && sky > 0 ? new SkyFootprint(dx, dy, sky, camera / sky, trail.Scale) : default;
    }

    private bool SurfaceAxis(in PathTrail trail, int ax, int ay, in GeometryHit h, out Double3 rate)
    {
        for (int side = 1; side >= -1; side -= 2)
        {
            double step = side * RayBundle.Offset;
            if (!Follow(in trail, step * ax, step * ay, out RayState3 ray, out InteriorTracer<TGeometry>? inside, out _)) continue;
            if (!LastLegCrossing(ray, inside, in h, out Double3 crossing)) continue;
            rate = (crossing - h.Position) / step;
            return true;
        }
        rate = default;
        return false;
    }

    private bool SkyAxis(in PathTrail trail, int ax, int ay, Double3 launch, Double3 end, out Double3 launchRate, out Double3 endRate)
    {
        // The camera's sky bundles' offset and order (RayBundle.SkyOffsetFor), so a sky seen in a mirror is filtered alike.
        double offset = RayBundle.SkyOffsetFor(trail.Scale);
        for (int k = 0, side = RayBundle.FirstSkySide(ax); k < 2; k++, side = -side)
        {
            double step = side * offset;
            if (!Follow(in trail, step * ax, step * ay, out RayState3 ray, out InteriorTracer<TGeometry>? inside, out Double3 launched) || inside is not null) continue;
            var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, SegmentCap>(
                new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, _refine.SingleRay), new SegmentCap(_maxSegmentsPerRay));
            TransportResult r = _transport.Advance(ray, ref sink, ref sink);
            if (sink.Search.Hit || r.Termination != TerminationCode.Escaped || r.Universe != 0) continue;
            launchRate = (launched - launch) / step;
            endRate = (r.Final.Direction.Normalized() - end) / step;
            return true;
        }
        launchRate = endRate = default;
        return false;
    }

    /// <summary>
    /// The neighbour ray of the trail's camera sample offset by (<paramref name="dx"/>, <paramref name="dy"/>) pixels,
    /// followed through every turn of the trail: its spawned ray after the last one (and the interior it starts in).
    /// </summary>
    private bool Follow(in PathTrail trail, double dx, double dy, out RayState3 ray, out InteriorTracer<TGeometry>? inside, out Double3 launched)
    {
        inside = null;
        launched = default;
        if (!_camera.TryGenerateRay(trail.FilmX + dx, trail.FilmY + dy, trail.LensU, trail.LensV, out ray)) return false;
        launched = ray.Direction.Normalized();
        RefineTally tally = _refine.SingleRay;
        for (int k = 0; k < trail.Count; k++)
        {
            (int instance, bool refracted) = trail[k];
            if (!Leg(ray, inside, ref tally, out GeometryHit hit, out Double3 direction) || hit.InstanceIndex != instance) return false;
            if (!Turn(in hit, direction, refracted, out ray, out inside)) return false;
        }
        return true;
    }

    /// <summary>A spawned ray's first hit, through the transport (or the interior's) and the Pass-2 search.</summary>
    private bool Leg(RayState3 start, InteriorTracer<TGeometry>? inside, ref RefineTally tally, out GeometryHit info, out Double3 direction)
    {
        if (inside is not null)
        {
            inside.Advance(start, _maxSegmentsPerRay, ref tally, out bool hit, out info, out direction, out _);
            return hit;
        }
        var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, SegmentCap>(
            new RayHitSearch<TTransport, TStart, TGeometry>(_transport, _geometry, _refine, tally), new SegmentCap(_maxSegmentsPerRay));
        _transport.Advance(start, ref sink, ref sink);
        tally = sink.Search.Tally;
        info = sink.Search.HitInfo; direction = sink.Search.Hit ? Arriving(ref sink.Search) : default;
        return sink.Search.Hit;
    }

    /// <summary>
    /// Where the neighbour's last leg meets the tangent plane of the centre's hit <paramref name="h"/>: the chain's
    /// crossing outside, or inside an interior field the neighbour's own hit on the same instance, taken to the plane.
    /// </summary>
    private bool LastLegCrossing(RayState3 ray, InteriorTracer<TGeometry>? inside, in GeometryHit h, out Double3 crossing)
    {
        if (inside is null) return RayBundle.TryPlaneCrossing(_transport, ray, h.Position, h.Normal, out crossing);
        RefineTally tally = _refine.SingleRay;
        crossing = default;
        if (!Leg(ray, inside, ref tally, out GeometryHit hit, out _) || hit.InstanceIndex != h.InstanceIndex) return false;
        Double3 n = h.Normal.Normalized();
        crossing = hit.Position - n * Double3.Dot(hit.Position - h.Position, n);
        return true;
    }

    /// <summary>The ray leaving hit <paramref name="h"/> (arriving along <paramref name="arriving"/>) by the branch the centre took there.</summary>
    private bool Turn(in GeometryHit h, Double3 arriving, bool refracted, out RayState3 ray, out InteriorTracer<TGeometry>? inside)
    {
        ray = default; inside = null;
        Double3 d = arriving.Normalized();
        Double3 facingNormal = Double3.Dot(h.Normal, d) > 0 ? -h.Normal : h.Normal, shading = facingNormal;
        int instance = h.InstanceIndex, material = _snapshot.Instances.MaterialIndex[instance];
        if (h.PrimitiveId >= 0)
            shading = MeshSurface.At(_snapshot.Meshes[_snapshot.Instances.MeshId[instance]].Mesh, _snapshot.Instances.LocalFromWorld[instance],
                h.PrimitiveId, h.U, h.V, facingNormal).Normal;
        MaterialTable m = _snapshot.Materials;
        MaterialKind kind = m.Kind.Length > material ? m.Kind[material] : MaterialKind.Diffuse;
        if (kind == MaterialKind.Mirror)
        {
            if (refracted) return false;
            ray = new RayState3(Spawn(h.Position, facingNormal), Interface.Reflect(d, shading));
            return true;
        }
        if (kind != MaterialKind.Dielectric) return false;
        bool entering = Double3.Dot(d, h.Normal) < 0;
        Double3 geometric = entering ? h.Normal : -h.Normal;
        double ior = DielectricSurface.InteriorIndex(_snapshot, material, h.Position, -h.Normal);
        double n1 = entering ? 1 : ior, n2 = entering ? ior : 1;
        Double3 facing = DielectricSurface.Normal(d, shading, geometric, n1, n2);
        if (refracted)
        {
            if (!Interface.Refract(d, facing, n1, n2, out Double3 t)) return false;
            ray = new RayState3(Spawn(h.Position, -geometric), t);
            inside = entering ? _interiors[material] : null;
        }
        else
        {
            ray = new RayState3(Spawn(h.Position, geometric), Interface.Reflect(d, facing));
            inside = entering ? null : _interiors[material];
        }
        return true;
    }
}
