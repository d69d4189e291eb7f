using System.Collections.Generic;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>One headless render: the scene, overrides of its settings, and where each output goes.</summary>
public sealed record RenderRequest
{
    /// <summary>The <see cref="OutputPng"/> that streams the PNG to standard output instead of a file.</summary>
    public const string StandardOutput = "-";

    public required string ScenePath { get; init; }
    /// <summary>8-bit sRGB PNG: a path ending in .png, or <see cref="StandardOutput"/>.</summary>
    public required string OutputPng { get; init; }
    /// <summary>Opens the stream <c>-o -</c> writes to (default: the process's standard output).</summary>
    public System.Func<System.IO.Stream>? OpenStandardOutput { get; init; }
    /// <summary>Optional linear float image: .pfm, .hdr, or .exr/.fits, which also hold the AOVs (<see cref="LayeredImage"/>).</summary>
    public string? OutputLinear { get; init; }
    /// <summary>AOV name → .npy path; names in <see cref="AovWriter.Names"/>. An .exr or .fits <see cref="OutputLinear"/> holds them too.</summary>
    public IReadOnlyDictionary<string, string> Aovs { get; init; } = new Dictionary<string, string>();
    /// <summary>AOVs stored only inside an .exr or .fits <see cref="OutputLinear"/> (CLI: <c>--aov NAME</c> without a file).</summary>
    public IReadOnlyList<string> EmbeddedAovs { get; init; } = [];
    /// <summary>Precision of an .exr's R, G, B channels: Half (the default, as compositing tools expect) or Float.</summary>
    public SampleType ExrSampleType { get; init; } = SampleType.Half;
    /// <summary>The command line recorded in the outputs' provenance (<see cref="Provenance"/>); null: none recorded.</summary>
    public string? CommandLine { get; init; }
    /// <summary>The frame of an animated scene to render (its tracks' values at that frame); null: a still scene, or an
    /// animated one at its first frame (<see cref="SceneFile.SceneLoadOptions.Frame"/>).</summary>
    public int? Frame { get; init; }
    public string? StatsJson { get; init; }
    public int? Width { get; init; }
    public int? Height { get; init; }
    public int? SamplesPerPixel { get; init; }
    public ulong? Seed { get; init; }
    /// <summary>The camera model replacing the scene's <c>camera.model</c> (<c>--camera</c>).</summary>
    public RendererCore.Scene.CameraModelKind? CameraModel { get; init; }
    /// <summary>A quality preset (<c>--quality</c>), applied under <see cref="Overrides"/> and the flags.</summary>
    public RenderQuality? Quality { get; init; }
    public int Threads { get; init; } = System.Environment.ProcessorCount;
    public ToneCurve ToneCurve { get; init; } = ToneCurve.AcesFitted;
    /// <summary>Legacy or Core (identical images headless; Legacy runs Pass-2 on one thread).</summary>
    public BackendMode Backend { get; init; } = BackendMode.Core;
    /// <summary>Stop after this many seconds with a valid progressive image (sample passes done so far).</summary>
    public double? TimeBudgetSeconds { get; init; }
    /// <summary>Pixels whose ray chains and hits are recorded for the overlay and polyline exports.</summary>
    public IReadOnlyList<(int X, int Y)> DebugPixels { get; init; } = [];
    /// <summary>Overlay PNG: the image with the debug rays and hit normals drawn on it.</summary>
    public string? OverlayPng { get; init; }
    /// <summary>Debug rays as polylines: .json or .obj.</summary>
    public string? Polylines { get; init; }
    /// <summary>Research Mode switchboard (preset, tier, determinism).</summary>
    public ResearchModeConfig Research { get; init; } = new();
    /// <summary>Typed overrides applied after the preset and before the command-line flags.</summary>
    public ResearchModeOverrides? Overrides { get; init; }
    /// <summary>Refuse files the scene references outside its folder (<see cref="Files.ReferencePolicy"/>; CLI <c>--confine</c>).</summary>
    public bool Confine { get; init; }
    /// <summary>Most bytes the render may allocate (<see cref="RenderMemoryEstimate"/>); null: 3/4 of the memory available.</summary>
    public long? MemoryLimitBytes { get; init; }
    /// <summary>Receives the one-line effective-configuration banner.</summary>
    public System.Action<string>? Log { get; init; }
}
