#nullable enable
using System;
using System.Collections.Generic;
using Godot;
using XPrimeRay.GodotAdapter;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;

namespace XPrimeRay.Addon;

/// <summary>
/// The film camera (charter §2, §13.6): a Camera3D whose <see cref="RenderStep"/> renders a bounded part of
/// the curved-ray film each frame and shows it through an ImageTexture. A frame starts by snapshotting the
/// scene (fields, a metric, primitives, light, environment) through the shared Godot mapping (<see cref="FilmFrame"/>);
/// Legacy casts Pass-2 through Godot physics on the main thread (meshes need colliders), Core uses the internal
/// geometry. A scene that cannot be rendered (e.g. the camera inside a black hole's horizon) is reported with
/// GD.PushError and turns <see cref="Rendering"/> off.
/// </summary>
[GlobalClass]
public partial class GrinFilmCamera : Camera3D
{
    /// <summary>Group the camera joins so probes and overlays find it without a path.</summary>
    public const string Group = "xprimeray_film_camera";

    private static readonly CameraDesc DC = new();
    private static readonly RenderSettingsDesc DR = new();
    private static readonly FrameBudgets DB = new();

    /// <summary>Render a step every frame (_Process). Turned off by the camera itself when the scene cannot be rendered; set it again once fixed.</summary>
    [Export] public bool Rendering { get; set; } = true;
    /// <summary>Legacy: Godot physics narrowphase, Pass-2 serial on the main thread (meshes need colliders). Core: internal geometry, all parallel. Gpu and Compare are refused: the film camera renders through CPU bands.</summary>
    [Export] public BackendMode Backend { get; set; } = BackendMode.Legacy;
    /// <summary>Start a new frame (new snapshot) when one completes, so the film follows the scene; off keeps the finished film.</summary>
    [Export] public bool Continuous { get; set; } = true;
    /// <summary>TextureRect that shows the film; empty creates a full-screen one on a CanvasLayer child.</summary>
    [Export] public NodePath FilmViewPath { get; set; } = new();
    /// <summary>Root of the scene to render; empty means the current scene.</summary>
    [Export] public NodePath SceneRootPath { get; set; } = new();
    /// <summary>Worker threads for Pass-1 (0 = one per logical core).</summary>
    /// <value>threads</value>
    [Export(PropertyHint.Range, "0,256,1")] public int Threads { get; set; }

    /// <summary>Film width (the scene file's <c>camera.resolution[0]</c>). The Camera3D's fov spans the film's height under keep_aspect Keep Height, its width under Keep Width.</summary>
    /// <value>pixels</value>
    [ExportGroup("Film")]
    [Export(PropertyHint.Range, "1,8192,1")] public int FilmWidth { get; set; } = DC.Width;
    /// <summary>Film height.</summary>
    /// <value>pixels</value>
    [Export(PropertyHint.Range, "1,8192,1")] public int FilmHeight { get; set; } = DC.Height;
    /// <summary>Rays per pixel; each frame renders them in passes, the film refining as they land.</summary>
    /// <value>samples per pixel</value>
    [Export(PropertyHint.Range, "1,1024,1")] public int SamplesPerPixel { get; set; } = DC.SamplesPerPixel;
    /// <summary>Multiplier on the film's linear radiance before it is shown.</summary>
    /// <value>factor</value>
    [Export] public double Exposure { get; set; } = DR.Exposure;

    /// <summary>Wall time a RenderStep aims to spend (soft: the band in progress always finishes).</summary>
    /// <value>milliseconds</value>
    [ExportGroup("Budgets")]
    [Export] public double UpdateEveryFrameBudgetMs { get; set; } = DB.UpdateEveryFrameBudgetMs;
    /// <summary>Rows a RenderStep may render at most.</summary>
    /// <value>rows</value>
    [Export] public int UpdateEveryFrameMaxRowsPerStep { get; set; } = DB.UpdateEveryFrameMaxRowsPerStep;
    /// <summary>A band slower than this is a budget overrun; the next band shrinks to one row.</summary>
    /// <value>milliseconds</value>
    [Export] public double RenderStepMaxMs { get; set; } = DB.RenderStepMaxMs;
    /// <summary>Pixel-samples a RenderStep may render at most.</summary>
    /// <value>pixel-samples</value>
    [Export] public long RenderStepMaxPixelsPerFrame { get; set; } = DB.RenderStepMaxPixelsPerFrame;
    /// <summary>Ray segments a RenderStep may produce at most.</summary>
    /// <value>segments</value>
    [Export] public long RenderStepMaxSegmentsPerFrame { get; set; } = DB.RenderStepMaxSegmentsPerFrame;
    /// <summary>Rows of the first band; with AdaptiveRows later bands follow the measured time per row.</summary>
    /// <value>rows</value>
    [Export] public int RowsPerFrame { get; set; } = DB.RowsPerFrame;
    /// <summary>Adapt the band height to the time budget.</summary>
    [Export] public bool AdaptiveRows { get; set; } = DB.AdaptiveRows;

    /// <summary>IntegratedField integrates the ray equation through the fields; AnalyticBend is the preview deflection β·t^γ·bendScale without field evaluation. Under a MetricSource3D light follows the metric's geodesics with the metric node's own Geodesics settings.</summary>
    [ExportGroup("Transport")]
    [Export] public TransportMode Transport { get; set; } = DR.Transport;
    /// <summary>Ray-equation integrator (RKF45 and DOPRI5 adaptive; Verlet and ImplicitMidpoint symplectic).</summary>
    [Export] public IntegratorKind Integrator { get; set; } = DR.Integrator;
    /// <summary>Absolute and relative local-error tolerance of the adaptive integrators.</summary>
    /// <value>dimensionless</value>
    [Export] public double Tolerance { get; set; } = DR.Tolerance;
    /// <summary>Nominal step of the fixed-step integrators; steps shrink where the ray bends.</summary>
    /// <value>scene length of arc</value>
    [Export] public double StepLength { get; set; } = DR.StepLength;
    /// <summary>Smallest step; must not exceed MaxStepLength.</summary>
    /// <value>scene length of arc</value>
    [Export] public double MinStepLength { get; set; } = DR.MinStepLength;
    /// <summary>Largest step (taken outside all fields).</summary>
    /// <value>scene length of arc</value>
    [Export] public double MaxStepLength { get; set; } = DR.MaxStepLength;
    /// <summary>A segment for the collision tests is emitted every this many steps.</summary>
    /// <value>steps</value>
    [Export] public int CollisionEveryNSteps { get; set; } = DR.CollisionEveryNSteps;
    /// <summary>Steps after which a ray is abandoned.</summary>
    /// <value>steps</value>
    [Export] public int MaxSteps { get; set; } = DR.MaxSteps;
    /// <summary>Rays farther than this from the world origin, moving away with no field ahead, escape to the background.</summary>
    /// <value>scene length</value>
    [Export] public double EscapeRadius { get; set; } = DR.EscapeRadius;
    /// <summary>Seed of the renderer's random choices (sub-pixel sample rotation), for reproducible films; a negative seed counts as 0.</summary>
    /// <value>—</value>
    [Export] public int Seed { get; set; } = (int)DR.Seed;
    /// <summary>AnalyticBend: β of the deflection angle β·t^γ·bendScale after path length t.</summary>
    /// <value>radians per (scene length)^γ</value>
    [Export] public double BendBeta { get; set; } = DR.BendBeta;
    /// <summary>AnalyticBend: the exponent γ.</summary>
    /// <value>dimensionless</value>
    [Export] public double BendGamma { get; set; } = DR.BendGamma;
    /// <summary>AnalyticBend: the overall factor bendScale.</summary>
    /// <value>factor</value>
    [Export] public double BendScale { get; set; } = DR.BendScale;

    /// <summary>Columns of the grid of film pixels whose rays FilmOverlay2D and RayBundle3D draw (0 = none).</summary>
    /// <value>pixels across</value>
    [ExportGroup("Debug")]
    [Export] public int OverlayColumns { get; set; }
    /// <summary>Rows of that grid (0 = none).</summary>
    /// <value>pixels down</value>
    [Export] public int OverlayRows { get; set; }

    private FrameOrchestrator? _orchestrator;
    private TextureRect? _view;
    private Image? _image;
    private ImageTexture? _texture;
    private byte[] _rgb = [];
    private string _lastWarnings = "";

    /// <summary>Snapshot of the frame in progress.</summary>
    public SceneSnapshot? Snapshot { get; private set; }
    /// <summary>The frame in progress: its film, telemetry and progress (null before the first frame or after an error).</summary>
    public FrameOrchestrator? Orchestrator => _orchestrator;
    /// <summary>What the last RenderStep did: time, rows, segments.</summary>
    public StepReport LastStep { get; private set; }
    /// <summary>Rays of the overlay pixels in the frame in progress.</summary>
    public DebugOverlayBus? Overlay { get; private set; }
    /// <summary>What the last snapshot could not represent.</summary>
    public IReadOnlyList<string> Warnings { get; private set; } = [];

    public override void _EnterTree() => AddToGroup(Group);

    public override void _Process(double delta)
    {
        if (Rendering) RenderStep();
    }

    /// <summary>Renders one budgeted step of the film (starting a frame when none is in progress) and shows it.</summary>
    public StepReport RenderStep()
    {
        if (_orchestrator is null || (_orchestrator.IsComplete && Continuous)) StartFrame();
        if (_orchestrator is null) return default;
        LastStep = _orchestrator.RenderStep();
        if (LastStep.Ran) Show(_orchestrator.Film);
        return LastStep;
    }

    /// <summary>Finds the camera at <paramref name="path"/> from <paramref name="from"/>, else the first in the group.</summary>
    public static GrinFilmCamera? Find(Node from, NodePath path)
    {
        if (!path.IsEmpty) return from.GetNodeOrNull<GrinFilmCamera>(path);
        foreach (Node n in from.GetTree().GetNodesInGroup(Group)) if (n is GrinFilmCamera c) return c;
        return null;
    }

    private void StartFrame()
    {
        Node? root = SceneRootPath.IsEmpty ? GetTree().CurrentScene ?? Owner : GetNodeOrNull(SceneRootPath);
        if (root is null) return;
        if (Backend is not (BackendMode.Legacy or BackendMode.Core))
        {
            // Gpu (and Compare) are not film-camera backends: the camera renders progressively through CPU bands.
            GD.PushError($"xPRIMEray: GrinFilmCamera.Backend {Backend} does not apply to the film camera; set it to Legacy or Core");
            Rendering = false;
            return;
        }
        var settings = new FilmFrameSettings(Budgets(), Threads > 0 ? Threads : System.Environment.ProcessorCount, OverlayColumns, OverlayRows);
        FilmBandsFactory bands = Backend == BackendMode.Legacy ? (snapshot, film, overlay) => LegacyBands(snapshot, root, film, overlay) : FilmFrame.CoreBands;
        var frame = FilmFrame.TryStart(LiveSceneReader.Read(root), root.Name, settings, bands, out IReadOnlyList<string> warnings, out string? error);
        Report(warnings);
        _orchestrator = frame?.Orchestrator;
        Snapshot = frame?.Snapshot;
        Overlay = frame?.Overlay;
        if (frame is not null) return;
        // Reported once: rendering stays off until the scene is fixed and Rendering is set again.
        GD.PushError($"xPRIMEray: {error}");
        Rendering = false;
    }

    private IBandRenderer LegacyBands(SceneSnapshot snapshot, Node root, FilmBuffer film, DebugOverlayBus? overlay)
    {
        var provider = GodotGeometryQueryProvider.Create(snapshot, root, GetWorld3D().DirectSpaceState);
        foreach (string path in provider.EntitiesWithoutCollider)
            GD.PushWarning($"xPRIMEray: {path} has no collider, so the Legacy backend (Godot physics) cannot hit it; add a StaticBody3D or use the Core backend.");
        return FilmFrame.LegacyBands(snapshot, provider, film, overlay);
    }

    private FrameBudgets Budgets() => new()
    {
        UpdateEveryFrameBudgetMs = UpdateEveryFrameBudgetMs,
        UpdateEveryFrameMaxRowsPerStep = UpdateEveryFrameMaxRowsPerStep,
        RenderStepMaxMs = RenderStepMaxMs,
        RenderStepMaxPixelsPerFrame = RenderStepMaxPixelsPerFrame,
        RenderStepMaxSegmentsPerFrame = RenderStepMaxSegmentsPerFrame,
        RowsPerFrame = RowsPerFrame,
        AdaptiveRows = AdaptiveRows,
    };

    private void Report(IReadOnlyList<string> warnings)
    {
        Warnings = warnings;
        string joined = string.Join("\n", warnings);
        if (joined == _lastWarnings) return; // once per change, not once per frame
        _lastWarnings = joined;
        foreach (string w in warnings) GD.PushWarning("xPRIMEray: " + w);
    }

    private void Show(FilmBuffer film)
    {
        if (_rgb.Length != FilmImage.ByteCount(film)) { _rgb = new byte[FilmImage.ByteCount(film)]; _image = null; }
        FilmImage.ToRgb8(film, Exposure, _rgb);
        if (_image is null || _texture is null)
        {
            _image = Image.CreateFromData(film.Width, film.Height, false, Image.Format.Rgb8, _rgb);
            _texture = ImageTexture.CreateFromImage(_image);
            View().Texture = _texture;
        }
        else
        {
            _image.SetData(film.Width, film.Height, false, Image.Format.Rgb8, _rgb);
            _texture.Update(_image);
        }
    }

    private TextureRect View()
    {
        if (_view is not null && IsInstanceValid(_view)) return _view;
        _view = FilmViewPath.IsEmpty ? null : GetNodeOrNull<TextureRect>(FilmViewPath);
        if (_view is null)
        {
            var layer = new CanvasLayer { Name = "XPrimeRayFilm" };
            _view = new TextureRect { StretchMode = TextureRect.StretchModeEnum.KeepAspectCentered, ExpandMode = TextureRect.ExpandModeEnum.IgnoreSize };
            _view.SetAnchorsPreset(Control.LayoutPreset.FullRect);
            layer.AddChild(_view);
            AddChild(layer);
        }
        return _view;
    }
}
