using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Reflection;
using System.Security.Cryptography;
using System.Threading;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Tiers;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// Scene file → snapshot → film → files, for the CLI and tests. Every output path is checked before the
/// render starts and the files are written as a set, so bad input never leaves a partial or clobbered file.
/// </summary>
public static class HeadlessRenderer
{
    /// <summary>The film a render produced and how far it got.</summary>
    public readonly record struct FrameOutcome(FilmBuffer Film, int SamplePassesDone, bool Complete);

    public const string Software = "xPRIMEray";

    /// <summary>The product version (Directory.Build.props), as <c>xprimeray --version</c> prints it.</summary>
    public static string Version { get; } =
        typeof(HeadlessRenderer).Assembly.GetCustomAttribute<AssemblyInformationalVersionAttribute>()?.InformationalVersion ?? "unknown";

    /// <summary>
    /// Renders <paramref name="request"/> and writes its outputs as a set (<see cref="OutputSet"/>): every path is checked
    /// and the memory the render needs is estimated before any work; after the render every file is written to its
    /// temporary and only then are they all put in place. A render interrupted before any row was finished writes
    /// nothing, so existing files keep their content (<see cref="RenderOutcome.OutputsWritten"/> is false).
    /// </summary>
    /// <exception cref="UsageException">A request or scene that cannot be rendered as asked (the message says how to fix it).</exception>
    /// <exception cref="OutputException">An output cannot be written; no output was changed.</exception>
    public static RenderOutcome Run(RenderRequest request, IProgress<RenderProgress>? progress = null,
        CancellationToken cancellation = default)
    {
        var outputs = OutputPaths(request);
        CheckOutputs(request, outputs);
        if (request.Threads < 1) throw new UsageException($"--threads must be at least 1 (got {request.Threads}).");

        if (request.TimeBudgetSeconds is { } budget && !(budget > 0)) throw new UsageException($"--time-budget must be a positive number of seconds (got {budget}).");
        if ((request.OverlayPng is not null || request.Polylines is not null) && request.DebugPixels.Count == 0)
            throw new UsageException("--overlay and --polylines need at least one --debug-pixel x,y to record.");

        var stats = new RenderStats();
        var clock = Stopwatch.StartNew();
        EffectiveConfig config;
        using (new PerfScope(stats, "load"))
            config = ResolveConfig(request);
        SceneDescription scene = config.Scene;
        request.Log?.Invoke(config.Banner);
        foreach (var (x, y) in request.DebugPixels)
            if (x < 0 || y < 0 || x >= scene.Camera.Width || y >= scene.Camera.Height)
                throw new UsageException($"--debug-pixel {x},{y} is outside the {scene.Camera.Width}x{scene.Camera.Height} film.");
        // The overlay draws chains through the pinhole projection; on another model's film its lines would be in the wrong place.
        if (request.OverlayPng is not null && scene.Camera.Model is not (RendererCore.Scene.CameraModelKind.Pinhole or RendererCore.Scene.CameraModelKind.ThinLens))
            throw new UsageException($"--overlay draws rays with the perspective projection, which the {RendererCore.CameraModel.FilmCamera.Name(scene.Camera.Model)} camera does not use; "
                + "render the overlay with --camera pinhole, or export the rays with --polylines.");
        RenderMemoryEstimate.Of(config, request).ThrowIfTooLarge(request.MemoryLimitBytes);
        var overlay = request.DebugPixels.Count > 0 ? new DebugOverlayBus(request.DebugPixels) : null;
        FrameOutcome frame = SceneFile.EntityLocator.Located(request.ScenePath,
            () => RenderFilm(config, request.Backend, request.Threads, overlay, stats, progress, cancellation));
        FilmBuffer film = frame.Film;
        var options = new RenderOptions { MaxSegmentsPerRay = config.MaxSegmentsPerRay };
        var violations = PerfStats.Check(film.Radiance, stats, options.MaxSegmentsPerRay);

        // Nothing finished: an all-black image would only replace whatever good file is there.
        bool write = film.RowsDone > 0 || !cancellation.IsCancellationRequested;
        int nanPixels = 0;
        using var set = new OutputSet();
        if (write)
            using (new PerfScope(stats, "output"))
            {
                byte[] rgb = FilmOutputs.Add(set, config, request, film, film.RowsDone, out nanPixels);
                if (overlay is not null && request.OverlayPng is { } overlayPath)
                {
                    OverlayPainter.Paint(rgb, film.Width, film.Height, scene.Camera, overlay.Rays);
                    set.Add(overlayPath, PngEncoder.Encode(rgb, film.Width, film.Height, 3));
                }
                if (overlay is not null && request.Polylines is { } polyPath) set.Add(polyPath, PolylineExport.Encode(polyPath, overlay.Rays));
            }
        clock.Stop();
        var outcome = new RenderOutcome(scene, film, stats, clock.Elapsed.TotalSeconds, nanPixels, write ? set.Paths.ToList() : [])
        {
            SamplePassesDone = frame.SamplePassesDone,
            Complete = frame.Complete,
            OutputsWritten = write,
            Violations = violations,
            Config = config,
            // The snapshot orders instances by ordinal entity path (SnapshotBuilder.Entities); the snapshot itself lives
            // inside the backend; mesh instances share the ordering with primitives. CliTraceTests checks this table against the tracer's snapshot.Geometry.Paths.
            InstancePaths = scene.Primitives.Select(p => p.Path).Concat(scene.MeshInstances.Select(m => m.Path)).OrderBy(p => p, StringComparer.Ordinal).ToArray(),
        };
        if (!write) return outcome;
        if (request.StatsJson is { } statsPath) set.Add(statsPath, StatsReport.ToJson(outcome, request));
        set.Commit();
        return outcome with { WrittenFiles = set.Paths.ToList() };
    }

    /// <summary>Every output path and name is usable, before any work: formats by extension, folders, no path twice.</summary>
    private static void CheckOutputs(RenderRequest request, List<string> outputs)
    {
        for (int i = 0; i < outputs.Count; i++)
        {
            // outputs[0] is the PNG, the one output that may stream.
            if (outputs[i] != RenderRequest.StandardOutput) OutputPathCheck.EnsureWritable(outputs[i]);
            else if (i > 0) throw new UsageException("only the PNG (-o -) can go to standard output; give the other outputs file names.");
        }
        var duplicate = outputs.Where(p => p != RenderRequest.StandardOutput).GroupBy(OutputPathCheck.Target, StringComparer.Ordinal).FirstOrDefault(g => g.Count() > 1);
        if (duplicate is not null) throw new UsageException($"two outputs would both be written to '{duplicate.Key}'; give each output its own path.");
        if (request.OutputPng != RenderRequest.StandardOutput) RequireExtension("--output", request.OutputPng, ".png", "xPRIMEray writes 8-bit PNG; float images go to --linear FILE.pfm or FILE.hdr");
        if (request.OverlayPng is { } overlayPng) RequireExtension("--overlay", overlayPng, ".png", "the overlay is an 8-bit PNG");
        if (request.OutputLinear is { } linear && !LinearImageWriter.IsSupported(linear) && !LayeredImage.IsSupported(linear))
            throw new UsageException($"linear image '{linear}' must end in .pfm, .hdr, .exr or .fits.");
        foreach (string name in request.EmbeddedAovs)
        {
            if (FilmAovs.Find(name) is null) throw new UsageException(FilmAovs.UnknownMessage(name));
            if (request.OutputLinear is not { } layered || !LayeredImage.IsSupported(layered))
                throw new UsageException($"--aov {name} without a file stores the AOV inside the linear image, which must then be an .exr or .fits (--linear FILE.exr); or give it a file: --aov {name}=FILE.npy.");
        }
        foreach (var (name, path) in request.Aovs)
        {
            if (FilmAovs.Find(name) is null) throw new UsageException(FilmAovs.UnknownMessage(name));
            RequireExtension($"--aov {name}", path, ".npy", "AOVs are NumPy arrays");
        }
        if (request.Polylines is { } poly && !poly.EndsWith(".json", StringComparison.OrdinalIgnoreCase) && !poly.EndsWith(".obj", StringComparison.OrdinalIgnoreCase))
            throw new UsageException($"--polylines '{poly}' must end in .json or .obj.");
    }

    private static void RequireExtension(string option, string path, string extension, string why)
    {
        if (!path.EndsWith(extension, StringComparison.OrdinalIgnoreCase))
            throw new UsageException($"{option} '{path}' must end in {extension} ({why}); the name would otherwise promise a format the file does not have.");
    }

    /// <summary>
    /// Renders the film of a resolved configuration — the one path for every tier (GRIN, Gordon media, metric scenes) that
    /// <c>render</c> and <c>compare</c> share: to completion through the chosen backend, or progressively (sample pass after
    /// sample pass) under the configuration's time budget. Ctrl-C (<paramref name="cancellation"/>) keeps the rows finished.
    /// </summary>
    /// <exception cref="UsageException">The scene cannot be rendered as set up (e.g. an observer that cannot exist at the camera).</exception>
    public static FrameOutcome RenderFilm(EffectiveConfig config, BackendMode backend, int threads, DebugOverlayBus? overlay, RenderStats stats,
        IProgress<RenderProgress>? progress = null, CancellationToken cancellation = default)
    {
        SceneDescription scene = config.Scene;
        var options = new RenderOptions
        {
            Threads = threads, Progress = progress, Cancellation = cancellation, Overlay = overlay,
            RowsPerBand = config.RowsPerBand, MaxSegmentsPerRay = config.MaxSegmentsPerRay,
        };
        try
        {
            if (backend == BackendMode.Legacy && scene.Camera.Adaptive.Enabled)
                throw new UsageException("adaptive sampling (camera.adaptive, --quality final) needs the core backend, whose Pass-2 shades each sample as it "
                    + "is traced; drop --backend legacy, or render with --quality draft or without camera.adaptive.");
            // Refused before any work, with the message trace gives for the same launch.
            if (scene.Metric is { } metric) TransportSelector.CheckCamera(metric, scene.Camera);
            if (config.TimeBudgetSeconds is not { } seconds)
            {
                FilmBuffer film = BackendSelector.Create(backend).RenderFrame(scene, options, stats);
                bool done = film.RowsDone == film.Height;
                return new FrameOutcome(film, done ? scene.Camera.SamplesPerPixel : 0, done);
            }
            if (backend == BackendMode.Gpu)
                throw new UsageException("a time budget renders progressively through the CPU band renderer; the gpu backend renders whole frames: " +
                    "drop the budget, or use --backend core");
            SceneSnapshot snapshot = SnapshotBuilder.Build(scene, stats);
            bool legacy = backend == BackendMode.Legacy;
            var bands = BandRenderers.Create(snapshot, new FilmBuffer(scene.Camera.Width, scene.Camera.Height), options.MaxSegmentsPerRay, overlay,
                deferPass2: legacy, threads: threads);
            // The deadline is checked between steps, so no step may plan for more than the whole budget.
            var budgets = new FrameBudgets { UpdateEveryFrameBudgetMs = Math.Min(100, seconds * 1000), UpdateEveryFrameMaxRowsPerStep = 1 << 20 };
            var orchestrator = new FrameOrchestrator(snapshot, budgets, threads, bands, serialPass2: legacy);
            orchestrator.RunUntil(TimeSpan.FromSeconds(seconds), cancellation, progress);
            stats.Merge(orchestrator.Stats);
            return new FrameOutcome(orchestrator.Film, orchestrator.SamplePassesDone, orchestrator.IsComplete);
        }
        catch (RendererCore.Relativity.Metrics.MetricSetupException e) { throw new UsageException(e.Message); }
    }

    /// <summary>
    /// Loads the scene and resolves the effective configuration: scene file, then the Research Mode preset,
    /// then the quality preset, then <see cref="RenderRequest.Overrides"/>, then the command-line flags (resolution, samples, seed, budget).
    /// </summary>
    public static EffectiveConfig ResolveConfig(RenderRequest r)
    {
        if (r.Width is <= 0 or > 16384) throw new UsageException($"--width must be in 1..16384 (got {r.Width}).");
        if (r.Height is <= 0 or > 16384) throw new UsageException($"--height must be in 1..16384 (got {r.Height}).");
        if (r.SamplesPerPixel is < 1) throw new UsageException($"--spp must be at least 1 (got {r.SamplesPerPixel}).");
        SceneDescription scene = LoadScene(r.ScenePath, r.Log, r.Confine, r.Frame);
        string sceneHash = Convert.ToHexString(SHA256.HashData(File.ReadAllBytes(r.ScenePath))).ToLowerInvariant();
        var flags = new ResearchModeOverrides
        {
            Film = new FilmOverrides { Width = r.Width, Height = r.Height, SamplesPerPixel = r.SamplesPerPixel, Seed = r.Seed, CameraModel = r.CameraModel },
            Budget = new BudgetOverrides { TimeBudgetSeconds = r.TimeBudgetSeconds },
        };
        ResearchModeOverrides? quality = r.Quality is { } q ? RenderQualityPresets.For(scene, q, r.SamplesPerPixel) : null;
        try { return ConfigResolver.Resolve(scene, sceneHash, r.Research, r.Overrides, flags, quality); }
        catch (ConfigRefusedException e) { throw new UsageException(e.Message); }
    }

    /// <summary>A scene file (.json) or a Godot text scene (.tscn, read without Godot; unsupported parts are warned about).</summary>
    /// <param name="path">The scene file.</param>
    /// <param name="log">Receives the warnings of a .tscn.</param>
    /// <param name="confine">Refuse references outside the scene's folder (a .tscn: its project folder); see <see cref="Files.ReferencePolicy"/>.</param>
    /// <param name="frame">The frame of an animated scene file (<see cref="SceneFile.SceneLoadOptions.Frame"/>); a .tscn has none.</param>
    public static SceneDescription LoadScene(string path, Action<string>? log, bool confine = false, int? frame = null)
    {
        if (!path.EndsWith(".tscn", StringComparison.OrdinalIgnoreCase)) return SceneLoading.Load(path, confine, frame);
        if (frame is not null) throw new UsageException($"--frames needs a scene file with an \"animation\"; '{path}' is a Godot scene, which has none.");
        SceneDescription scene;
        IReadOnlyList<string> warnings;
        using (confine ? Files.ReferencePolicy.Confine(Godot.TscnSceneLoader.ProjectRoot(path)) : null)
            scene = Godot.TscnSceneLoader.Load(path, out warnings);
        foreach (string w in warnings) log?.Invoke($"warning: {w}");
        return scene;
    }

    private static List<string> OutputPaths(RenderRequest r)
    {
        var list = new List<string> { r.OutputPng };
        if (r.OverlayPng is not null) list.Add(r.OverlayPng);
        if (r.Polylines is not null) list.Add(r.Polylines);
        if (r.OutputLinear is not null) list.Add(r.OutputLinear);
        list.AddRange(r.Aovs.Values);
        if (r.StatsJson is not null) list.Add(r.StatsJson);
        return list;
    }
}
