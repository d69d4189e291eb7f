using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Creates the band renderer for a snapshot's transport choice and a geometry provider.</summary>
public static class BandRenderers
{
    public static IBandRenderer Create<TGeometry>(SceneSnapshot snapshot, TGeometry geometry, FilmBuffer film,
        int maxSegmentsPerRay, DebugOverlayBus? overlay = null) where TGeometry : struct, IGeometryQueryProvider
    {
        var factory = new Factory<TGeometry>(snapshot, geometry, film, maxSegmentsPerRay, overlay);
        TransportSelector.Run(snapshot, factory);
        return factory.Created!;
    }

    /// <summary>The internal geometry of the snapshot (analytic primitives and meshes, two-level BVH).</summary>
    public static IBandRenderer Create(SceneSnapshot snapshot, FilmBuffer film, int maxSegmentsPerRay, DebugOverlayBus? overlay = null) =>
        Create(snapshot, new BVHGeometryQueryProvider(snapshot), film, maxSegmentsPerRay, overlay);

    private sealed class Factory<TGeometry>(SceneSnapshot snapshot, TGeometry geometry, FilmBuffer film, int maxSegments, DebugOverlayBus? overlay)
        : ITransportConsumer where TGeometry : struct, IGeometryQueryProvider
    {
        public IBandRenderer? Created;

        public void Run<TTransport>(TTransport transport) where TTransport : struct, IRayTransport =>
            Created = new BandRenderer<TTransport, TGeometry>(snapshot, transport, geometry, film, maxSegments) { Overlay = overlay };
    }
}
