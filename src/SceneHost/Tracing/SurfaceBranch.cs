using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Optics;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>The one branch <c>trace</c> follows at a mirror or dielectric surface, with the same optics as the renderer's <see cref="SurfacePaths{TTransport, TStart, TGeometry}"/>.</summary>
internal static class SurfaceBranch
{
    /// <summary>
    /// False for a surface that ends the ray (diffuse, emissive). Otherwise the spawned ray's start and the event: at a
    /// dielectric the refracted ray with weight T (the reflected one under total internal reflection), at a mirror the
    /// reflection with its largest channel reflectance as weight.
    /// </summary>
    /// <remarks><paramref name="medium"/>: the snapshot whose transport carries the spawned ray — <paramref name="snapshot"/>,
    /// or the medium of a dielectric filled by a field when the ray goes (or stays) inside it.</remarks>
    public static bool Follow(SceneSnapshot snapshot, in GeometryHit hit, Double3 arriving, out RayState3 next, out TraceInterfaceEvent e,
        int segment, double pathLength, out SceneSnapshot medium)
    {
        next = default; e = null!; medium = snapshot;
        int material = snapshot.Instances.MaterialIndex[hit.InstanceIndex];
        MaterialKind kind = snapshot.Materials.Kind[material];
        if (kind is not (MaterialKind.Mirror or MaterialKind.Dielectric)) return false;
        Double3 d = arriving.Normalized();
        bool entering = Double3.Dot(d, hit.Normal) < 0;
        Double3 geometric = entering ? hit.Normal : -hit.Normal, facing = geometric;
        if (hit.PrimitiveId >= 0)
        {
            // A mesh reflects and refracts in its interpolated normal, as the renderer does.
            var mesh = snapshot.Meshes[snapshot.Instances.MeshId[hit.InstanceIndex]].Mesh;
            facing = MeshSurface.At(mesh, snapshot.Instances.LocalFromWorld[hit.InstanceIndex], hit.PrimitiveId, hit.U, hit.V, geometric).Normal;
        }
        double offset = SpawnedRays.Offset * (1 + hit.Position.MaxAbsComponent());
        if (kind == MaterialKind.Mirror)
        {
            Double3 tint = snapshot.Materials.BaseColor[material];
            double w = System.Math.Max(tint.X, System.Math.Max(tint.Y, tint.Z));
            next = new RayState3(hit.Position + geometric * offset, Interface.Reflect(d, facing), pathLength);
            e = new TraceInterfaceEvent(InterfaceEvent.Reflect, segment, hit.Position, pathLength, w, 0);
            return true;
        }
        double ior = DielectricSurface.InteriorIndex(snapshot, material, hit.Position, -hit.Normal);
        double n1 = entering ? 1 : ior, n2 = entering ? ior : 1;
        facing = DielectricSurface.Normal(d, facing, geometric, n1, n2);
        InterfaceEvent ev = Interface.FollowTransmitted(d, facing, n1, n2, out Double3 outgoing, out double weight, out double other);
        Double3 side = ev == InterfaceEvent.Refract ? -geometric : geometric;
        next = new RayState3(hit.Position + side * offset, outgoing, pathLength);
        e = new TraceInterfaceEvent(ev, segment, hit.Position, pathLength, weight, other);
        // In through the surface, or reflected back inside it: the interior's own transport.
        if (entering == (ev == InterfaceEvent.Refract) && snapshot.InteriorOf(material) is { } inside) medium = inside;
        return true;
    }
}
