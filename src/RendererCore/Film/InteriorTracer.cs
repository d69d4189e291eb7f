using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>
/// Carries rays inside a dielectric whose interior is a field (<see cref="SceneSnapshot.InteriorOf"/>): the medium
/// snapshot's own transport (the scene's integrator and settings over that one field) with the scene's Pass-2 search.
/// One virtual call per interior ray; the steps run in the specialised transport.
/// </summary>
internal abstract class InteriorTracer<TGeometry> where TGeometry : struct, IGeometryQueryProvider
{
    /// <summary>
    /// Advances <paramref name="start"/> to its first surface hit (or its end), as a spawned ray of the surface paths;
    /// <paramref name="hitDirection"/> is the path's tangent at the hit (<see cref="DielectricSurface.ArrivingTangent"/>).
    /// </summary>
    public abstract TransportResult Advance(RayState3 start, int maxSegments, ref RefineTally tally, out bool hit, out GeometryHit info,
        out Common.Double3 hitDirection, out long candidates);

    /// <summary>The tracer of <paramref name="medium"/>'s transport over <paramref name="geometry"/>.</summary>
    public static InteriorTracer<TGeometry> For(SceneSnapshot medium, TGeometry geometry)
    {
        var factory = new Factory(medium, geometry);
        TransportSelector.Run(medium, factory);
        return factory.Created!;
    }

    private sealed class Factory(SceneSnapshot medium, TGeometry geometry) : ITransportConsumer
    {
        public InteriorTracer<TGeometry>? Created;
        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct =>
            Created = new Of<TTransport, TStart>(transport, geometry, RefinePolicy.Of(medium, transport.CanRetrace), medium.FieldSystem);
    }

    private sealed class Of<TTransport, TStart>(TTransport transport, TGeometry geometry, RefinePolicy refine, Fields.FieldSystem field) : InteriorTracer<TGeometry>
        where TTransport : struct, IRayTransport<TStart> where TStart : struct
    {
        public override TransportResult Advance(RayState3 start, int maxSegments, ref RefineTally tally, out bool hit, out GeometryHit info,
            out Common.Double3 hitDirection, out long candidates)
        {
            var sink = new RefinedFirstHitSink<TTransport, TStart, TGeometry, SegmentCap>(
                new RayHitSearch<TTransport, TStart, TGeometry>(transport, geometry, refine, tally), new SegmentCap(maxSegments));
            TransportResult r = transport.Advance(start, ref sink, ref sink);
            tally = sink.Search.Tally;
            hit = sink.Search.Hit; info = sink.Search.HitInfo; candidates = sink.Search.Candidates;
            // The surface refracts the path's tangent where it arrives, not the chord it was found on.
            hitDirection = !hit ? default
                : typeof(TStart) == typeof(RayState3) ? DielectricSurface.ArrivingTangent(in field, Unsafe.As<TStart, RayState3>(ref sink.Search.HitPieceState), info.Position)
                : sink.Search.HitDirection;
            return r;
        }
    }
}
