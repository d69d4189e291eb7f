using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Geometry;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.SceneHost.Godot;

namespace XPrimeRay.GodotAdapter;

/// <summary>Makes a frame's band renderer once the snapshot and film exist (the backend's choice of geometry).</summary>
public delegate IBandRenderer FilmBandsFactory(SceneSnapshot snapshot, FilmBuffer film, DebugOverlayBus? overlay);

/// <summary>How GrinFilmCamera schedules a frame: budgets, Pass-1 threads and the overlay's pixel grid.</summary>
public sealed record FilmFrameSettings(FrameBudgets Budgets, int Threads, int OverlayColumns = 0, int OverlayRows = 0);

/// <summary>
/// One film frame as GrinFilmCamera starts it: the scene mapped and snapshotted, its band renderer (either backend, any
/// tier: GRIN and metric scenes share the pipeline) and the orchestrator whose RenderStep renders it. A scene that
/// cannot be rendered — a node the mapping refuses, an invalid entity, a camera the metric cannot carry (inside a
/// horizon) — gives no frame and the message to report. Engine-free, so the start and its refusals are tested without Godot.
/// </summary>
public sealed class FilmFrame
{
    /// <summary>Segments a ray may emit before it is cut off.</summary>
    public const int MaxSegmentsPerRay = 1 << 16;

    private FilmFrame(SceneSnapshot snapshot, FrameOrchestrator orchestrator, DebugOverlayBus? overlay)
    {
        Snapshot = snapshot; Orchestrator = orchestrator; Overlay = overlay;
    }

    public SceneSnapshot Snapshot { get; }
    public FrameOrchestrator Orchestrator { get; }
    /// <summary>Rays of the overlay pixels (null: no overlay grid).</summary>
    public DebugOverlayBus? Overlay { get; }

    /// <summary>
    /// Maps <paramref name="root"/>, builds its snapshot and bands and the orchestrator; null with <paramref name="error"/>
    /// when the scene cannot be rendered. <paramref name="warnings"/> lists what the mapping worked around either way.
    /// </summary>
    public static FilmFrame? TryStart(GodotNode root, string sceneName, FilmFrameSettings settings, FilmBandsFactory bands,
        out IReadOnlyList<string> warnings, out string? error)
    {
        var list = new List<string>();
        warnings = list;
        error = null;
        try
        {
            SceneSnapshot snapshot = RendererCore.Snapshot.SnapshotBuilder.Build(GodotSceneMapper.Map(root, list, sceneName));
            var film = new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height);
            (int X, int Y)[] pixels = DebugGeometry.PixelGrid(film.Width, film.Height, settings.OverlayColumns, settings.OverlayRows);
            DebugOverlayBus? overlay = pixels.Length > 0 ? new DebugOverlayBus(pixels) : null;
            IBandRenderer renderer = bands(snapshot, film, overlay);
            return new FilmFrame(snapshot, new FrameOrchestrator(snapshot, settings.Budgets, settings.Threads, renderer), overlay);
        }
        catch (GodotSceneException e) { error = e.Message; }
        catch (SnapshotBuildException e) { error = e.Message; }
        catch (MetricSetupException e) { error = e.Message; }
        return null;
    }

    /// <summary>The Core backend: the internal geometry, both passes parallel.</summary>
    public static IBandRenderer CoreBands(SceneSnapshot snapshot, FilmBuffer film, DebugOverlayBus? overlay) =>
        BandRenderers.Create(snapshot, film, MaxSegmentsPerRay, overlay);

    /// <summary>
    /// The Legacy backend: Pass-1 parallel, Pass-2 on the calling thread through <paramref name="geometry"/> (Godot's
    /// physics, which only the main thread may query). A scene without geometry, such as a lone metric, queries nothing.
    /// </summary>
    public static IBandRenderer LegacyBands<TGeometry>(SceneSnapshot snapshot, TGeometry geometry, FilmBuffer film, DebugOverlayBus? overlay)
        where TGeometry : struct, IGeometryQueryProvider =>
        new SerialPass2Bands(BandRenderers.Create(snapshot, geometry, film, MaxSegmentsPerRay, overlay, deferPass2: true));
}
