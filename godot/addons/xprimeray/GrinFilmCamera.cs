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

    [Export] public bool Rendering { get; set; } = true;
    /// <summary>Legacy: Godot physics narrowphase, Pass-2 serial. Core: internal geometry, all parallel. Compare renders as Core.</summary>
    [Export] public BackendMode Backend { get; set; } = BackendMode.Legacy;
    /// <summary>Start a new frame (new snapshot) when one completes, so the film follows the scene.</summary>
    [Export] public bool Continuous { get; set; } = true;
    /// <summary>TextureRect that shows the film; empty creates a full-screen overlay.</summary>
    [Export] public NodePath FilmViewPath { get; set; } = new();
    /// <summary>Root of the scene to render; empty means the current scene.</summary>
    [Export] public NodePath SceneRootPath { get; set; } = new();
    /// <summary>Worker threads for Pass-1 (0 = all cores).</summary>
    [Export(PropertyHint.Range, "0,256,1")] public int Threads { get; set; }

    [ExportGroup("Film")]
    [Export(PropertyHint.Range, "1,8192,1")] public int FilmWidth { get; set; } = DC.Width;
    [Export(PropertyHint.Range, "1,8192,1")] public int FilmHeight { get; set; } = DC.Height;
    [Export(PropertyHint.Range, "1,1024,1")] public int SamplesPerPixel { get; set; } = DC.SamplesPerPixel;
    [Export] public double Exposure { get; set; } = DR.Exposure;

    [ExportGroup("Budgets")]
    [Export] public double UpdateEveryFrameBudgetMs { get; set; } = DB.UpdateEveryFrameBudgetMs;
    [Export] public int UpdateEveryFrameMaxRowsPerStep { get; set; } = DB.UpdateEveryFrameMaxRowsPerStep;
    [Export] public double RenderStepMaxMs { get; set; } = DB.RenderStepMaxMs;
    [Export] public long RenderStepMaxPixelsPerFrame { get; set; } = DB.RenderStepMaxPixelsPerFrame;
    [Export] public long RenderStepMaxSegmentsPerFrame { get; set; } = DB.RenderStepMaxSegmentsPerFrame;
    [Export] public int RowsPerFrame { get; set; } = DB.RowsPerFrame;
    [Export] public bool AdaptiveRows { get; set; } = DB.AdaptiveRows;

    [ExportGroup("Transport")]
    [Export] public TransportMode Transport { get; set; } = DR.Transport;
    [Export] public IntegratorKind Integrator { get; set; } = DR.Integrator;
    [Export] public double Tolerance { get; set; } = DR.Tolerance;
    [Export] public double StepLength { get; set; } = DR.StepLength;
    [Export] public double MinStepLength { get; set; } = DR.MinStepLength;
    [Export] public double MaxStepLength { get; set; } = DR.MaxStepLength;
    [Export] public int CollisionEveryNSteps { get; set; } = DR.CollisionEveryNSteps;
    [Export] public int MaxSteps { get; set; } = DR.MaxSteps;
    [Export] public double EscapeRadius { get; set; } = DR.EscapeRadius;
    [Export] public int Seed { get; set; } = (int)DR.Seed;
    [Export] public double BendBeta { get; set; } = DR.BendBeta;
    [Export] public double BendGamma { get; set; } = DR.BendGamma;
    [Export] public double BendScale { get; set; } = DR.BendScale;

    /// <summary>Grid of pixels whose rays FilmOverlay2D and RayBundle3D draw (0 = none).</summary>
    [ExportGroup("Debug")]
    [Export] public int OverlayColumns { get; set; }
    [Export] public int OverlayRows { get; set; }

    private FrameOrchestrator? _orchestrator;
    private TextureRect? _view;
    private Image? _image;
    private ImageTexture? _texture;
    private byte[] _rgb = [];
    private string _lastWarnings = "";

    /// <summary>Snapshot of the frame in progress.</summary>
    public SceneSnapshot? Snapshot { get; private set; }
    public FrameOrchestrator? Orchestrator => _orchestrator;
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
        FilmFrame? frame = FilmFrame.TryStart(LiveSceneReader.Read(root), root.Name, settings, bands, out IReadOnlyList<string> warnings, out string? error);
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
