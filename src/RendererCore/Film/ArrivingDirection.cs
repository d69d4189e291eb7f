using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.RendererCore.Transport.Grin;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// The direction a path arrives at a surface in, as the surface's material needs it (shared by the renderer and
/// <c>trace</c>). A mirror reflects, and glass reflects and refracts, the path's tangent; in a GRIN field the chord the
/// hit was found on is off that tangent by about |a|·L/2 (1e-3 rad where a lens bends hard over a τ-bounded piece), so
/// for those materials the tangent is rebuilt from the piece's start state (<see cref="DielectricSurface.ArrivingTangent"/>).
/// Diffuse and emissive surfaces use the direction only to face their normal and keep the chord.
/// </summary>
public static class ArrivingDirection
{
    /// <summary>Whether paths of <typeparamref name="TTransport"/> bend in <paramref name="snapshot"/>'s own fields (the Tier-0 GRIN transport in a scene with fields).</summary>
    public static bool BendsInFields<TTransport>(SceneSnapshot snapshot)
        => snapshot.FieldSystem.FieldCount > 0 && typeof(TTransport).IsGenericType
            && typeof(TTransport).GetGenericTypeDefinition() == typeof(GrinRayTransport<,>);

    /// <summary>
    /// The arriving direction at hit <paramref name="h"/>, found on the chord <paramref name="chord"/> whose start state is
    /// <paramref name="pieceStart"/>: the chord unless <paramref name="bends"/> (<see cref="BendsInFields{TTransport}"/>) and the
    /// hit's material is a mirror or dielectric.
    /// </summary>
    public static Double3 Of<TStart>(SceneSnapshot snapshot, bool bends, in GeometryHit h, Double3 chord, ref TStart pieceStart) where TStart : struct
    {
        if (!bends || typeof(TStart) != typeof(RayState3)) return chord;
        int material = snapshot.Instances.MaterialIndex[h.InstanceIndex];
        MaterialKind kind = snapshot.Materials.Kind.Length > material ? snapshot.Materials.Kind[material] : MaterialKind.Diffuse;
        if (kind is not (MaterialKind.Mirror or MaterialKind.Dielectric)) return chord;
        ref RayState3 start = ref Unsafe.As<TStart, RayState3>(ref pieceStart);
        // A search that did not keep the piece's state (none to rebuild the tangent from) leaves the chord.
        return start.Direction == default ? chord : DielectricSurface.ArrivingTangent(snapshot.FieldSystem, start, h.Position);
    }
}
