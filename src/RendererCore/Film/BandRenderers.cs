using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Creates the band renderer for a snapshot's transport choice (any tier) and a geometry provider.</summary>
public static class BandRenderers
{
    /// <summary>
    /// The band renderer of the snapshot's transport over <paramref name="geometry"/>. <paramref name="deferPass2"/> buffers
    /// chains and runs Pass-2 in <see cref="IBandRenderer.Pass2"/>: for geometry providers that must not be called from
    /// Pass-1's workers (host physics engines). The image is the same either way.
    /// </summary>
    /// <exception cref="XPrimeRay.RendererCore.Relativity.Metrics.MetricSetupException">The metric's observer cannot exist at the camera, or the camera has no chart point.</exception>
    /// <remarks><c>threads</c>: threads of the stages run here, before the frame's own rays (an atlas's far-mouth films); 0: every core.</remarks>
    public static IBandRenderer Create<TGeometry>(SceneSnapshot snapshot, TGeometry geometry, FilmBuffer film,
        int maxSegmentsPerRay, DebugOverlayBus? overlay = null, bool deferPass2 = false, int threads = 0) where TGeometry : struct, IGeometryQueryProvider
    {
        // Each universe of an atlas has geometry of its own, which only the internal per-universe BVHs know.
        if (snapshot.Atlas is not null && typeof(TGeometry) != typeof(AtlasGeometryQueryProvider))
            throw new ArgumentException($"a scene with wormhole universes is rendered with the internal geometry (the Core backend), not {typeof(TGeometry).Name}: choose the Core backend", nameof(geometry));
        // Throat compositing renders the far mouths' films once, before the frame's own rays, on the render's threads
        // (the films do not depend on how many).
        ThroatComposite? composite = snapshot.Atlas?.Desc.Compositing == Scene.AtlasCompositing.Film
            ? ThroatComposite.Render(snapshot, threads > 0 ? threads : Environment.ProcessorCount, maxSegmentsPerRay) : null;
        var factory = new Factory<TGeometry>(snapshot, geometry, film, maxSegmentsPerRay, overlay, deferPass2, composite);
        TransportSelector.Run(snapshot, factory);
        return factory.Created!;
    }

    /// <summary>The internal geometry of the snapshot (analytic primitives and meshes, two-level BVH).</summary>
    public static IBandRenderer Create(SceneSnapshot snapshot, FilmBuffer film, int maxSegmentsPerRay, DebugOverlayBus? overlay = null,
        bool deferPass2 = false, int threads = 0) =>
        snapshot.Atlas is null ? Create(snapshot, new BVHGeometryQueryProvider(snapshot), film, maxSegmentsPerRay, overlay, deferPass2, threads)
            : Create(snapshot, new AtlasGeometryQueryProvider(snapshot), film, maxSegmentsPerRay, overlay, deferPass2, threads);

    private sealed class Factory<TGeometry>(SceneSnapshot snapshot, TGeometry geometry, FilmBuffer film, int maxSegments,
        DebugOverlayBus? overlay, bool deferPass2, ThroatComposite? composite) : ITransportConsumer where TGeometry : struct, IGeometryQueryProvider
    {
        public IBandRenderer? Created;

        public void Run<TTransport, TStart>(TTransport transport) where TTransport : struct, IRayTransport<TStart> where TStart : struct =>
            Created = new BandRenderer<TTransport, TStart, TGeometry>(snapshot, transport, geometry, film, maxSegments, deferPass2) { Overlay = overlay, Composite = composite };
    }
}
