using System;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.RendererCore.RenderBackends;

/// <summary>
/// The charter's Legacy path: snapshot on the calling thread, Pass-1 parallel per band, Pass-2 serialised on
/// the calling thread through an <see cref="Geometry.IGeometryQueryProvider"/> — what a host physics engine
/// that is not thread-safe (Godot's DirectSpaceState) needs, so each band's chains are buffered between the passes.
/// Headless it uses the internal geometry, so its image and AOVs equal Core's bit for bit (Core tests segments as they
/// are produced; Legacy reports the steps and segments up to the hit as Core does, though its rays integrated further).
/// </summary>
public sealed class LegacyBackend : IRenderBackend
{
    public BackendMode Mode => BackendMode.Legacy;

    public FilmBuffer RenderFrame(SceneDescription scene, RenderOptions options, RenderStats stats)
    {
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene, stats, Math.Max(1, options.Threads));
        var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
        IBandRenderer bands = BandRenderers.Create(snapshot, film, options.MaxSegmentsPerRay, options.Overlay, deferPass2: true, threads: options.Threads);
        FrameRenderer.Render(bands, snapshot, options with { SerialPass2 = true }, stats);
        return film;
    }
}
