using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Threading;
using System.Threading.Tasks;
using Spectre.Console;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray render [SCENE.json] …</c>: renders a scene file to PNG (and optional float image, AOVs, stats).</summary>
internal static class RenderCommand
{
    public static Command Create()
    {
        var scene = new Argument<string?>("scene") { Description = "Scene file (xprimeray-scene/1 JSON). Default: the bundled demo scene.", Arity = ArgumentArity.ZeroOrOne };
        var output = new Option<string?>("--output", "-o") { Description = "PNG to write (8-bit sRGB; the name must end in .png, or - for standard output). Default: <scene name>.png in the current folder." };
        var width = new Option<int?>("--width") { Description = "Film width in pixels (overrides the scene).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var height = new Option<int?>("--height") { Description = "Film height in pixels (overrides the scene).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var spp = new Option<int?>("--spp") { Description = "Samples per pixel (overrides the scene).", CustomParser = r => ValueArguments.WholeNumber(r) };
        var camera = new Option<string?>("--camera") { Description = "Camera model (overrides the scene's camera.model): " + XPrimeRay.RendererCore.CameraModel.FilmCamera.Names + "." };
        var quality = new Option<RenderQuality?>("--quality") { Description = "draft: 1 centre sample per pixel, box filter. final: adaptive 8–64 spp to 2 % noise, Gaussian filter, integration tolerance tightened to 1e-8 (GRIN) or 1e-9 (metric). Flags and --set still override it.", CustomParser = r => ValueArguments.Choice<RenderQuality>(r) };
        var threads = new Option<int>("--threads") { Description = "Worker threads for every stage (BVH builds, both passes); the image is identical for any count.", DefaultValueFactory = _ => Environment.ProcessorCount, CustomParser = ValueArguments.WholeNumber };
        var seed = new Option<ulong?>("--seed") { Description = "Seed of the per-pixel sample streams (overrides the scene).", CustomParser = r => ValueArguments.Seed(r) };
        var aov = new Option<string[]>("--aov") { Description = "Write an AOV: NAME=FILE.npy, repeatable; an .exr or .fits --linear image holds it too, and NAME alone stores it there only. Names: " + string.Join(", ", AovWriter.Names.Keys) + ".", AllowMultipleArgumentsPerToken = false };
        var stats = new Option<string?>("--stats") { Description = "Write counters and per-stage timings as JSON." };
        var linear = new Option<string?>("--linear") { Description = "Also write the linear radiance as a float image: .pfm, .hdr, .exr (with the AOVs as channels) or .fits (with the AOVs as extensions)." };
        var exrType = new Option<string?>("--exr-precision") { Description = "half (default) or float: the precision of an .exr --linear image's R, G, B channels." };
        var tone = new Option<ToneCurve>("--tonemap") { Description = "Tone curve for the PNG: Clamp, Reinhard or AcesFitted.", DefaultValueFactory = _ => ToneCurve.AcesFitted, CustomParser = ValueArguments.Choice<ToneCurve> };
        var quiet = new Option<bool>("--quiet", "-q") { Description = "No progress bar or summary." };
        var backend = new Option<string>("--backend") { Description = "core (task graph, all parallel), legacy (Pass-2 on one thread, as a host physics engine needs) or gpu (ILGPU kernels: CUDA, else the CPU accelerator; metric scenes, GRIN scenes with analytic fields and Gordon media, flat or on a metric; Pass-2 on the device, the rays that need curved-hit refinement on the CPU; shading on the CPU).", DefaultValueFactory = _ => "core" };
        var budget = new Option<double?>("--time-budget") { Description = "Stop after SECONDS with a valid progressive image (the sample passes finished so far).", CustomParser = r => ValueArguments.FiniteNumber(r) };
        var debugPixel = new Option<Double2Arg[]>("--debug-pixel") { Description = "Record the ray of pixel x,y for --overlay/--polylines; repeatable.", CustomParser = ParsePixels };
        var overlay = new Option<string?>("--overlay") { Description = "PNG of the image with the debug rays (green), hits (yellow) and hit normals (magenta) drawn on it." };
        var polylines = new Option<string?>("--polylines") { Description = "The debug rays as polylines: FILE.json or FILE.obj." };

        var preset = new Option<ResearchPreset?>("--preset") { Description = "Research Mode preset: Off, Validate (Tier 1), PaperMatch (Tier 2) or StressTest." };
        var tier = new Option<IntegratorTier?>("--tier") { Description = "Tier to enforce: Tier0_Preview, Tier1_ErrorBounded or Tier2_InvariantPreserving (refuses settings that break it)." };
        var deterministic = new Option<bool>("--deterministic") { Description = "DeterministicMode: no unseeded randomness, fixed work order." };
        var set = new Option<string[]>("--set") { Description = "Research Mode override GROUP.KEY=VALUE, repeatable (e.g. raymarch.tolerance=1e-9). Keys: " + string.Join(", ", ResearchOverrideParser.Keys.Keys) + ".", AllowMultipleArgumentsPerToken = false };

        var frames = new Option<string?>("--frames") { Description = "Render frames A..B (both included) of an animated scene, each to numbered files: shot.png → shot.0001.png …, or the place marked by #s (shot.###.png → shot.001.png)." };
        var movie = new Option<string?>("--movie") { Description = "With --frames: assemble the PNG frames into OUT.mp4 with ffmpeg (H.264, the scene's fps)." };
        var confine = new Option<bool>("--confine") { Description = "Refuse files the scene references outside its folder (absolute paths, ../, res://../, links leading out): for rendering scenes written by others." };
        var command = new Command("render", "Render a scene to a PNG.") { scene, output, width, height, spp, camera, quality, threads, seed, aov, stats, linear, exrType, tone, quiet, backend, budget, debugPixel, overlay, polylines, preset, tier, deterministic, set, confine, frames, movie };
        var split = new SplitOptions();
        split.AddTo(command);
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string scenePath = parse.GetValue(scene) ?? SceneLoading.DefaultScenePath;
            SceneArgument.RequireExisting(scenePath);
            string png = parse.GetValue(output) ?? Path.GetFileNameWithoutExtension(scenePath) + ".png";
            if (png == RenderRequest.StandardOutput && !Console.IsOutputRedirected)
                throw new UsageException("-o - writes PNG bytes to standard output, which is a terminal here; redirect it (-o - > image.png) or pipe it.");
            var request = new RenderRequest
            {
                ScenePath = scenePath,
                Confine = parse.GetValue(confine),
                OutputPng = png,
                OutputLinear = parse.GetValue(linear),
                Aovs = ParseAovs(parse.GetValue(aov) ?? [], out var embedded),
                EmbeddedAovs = embedded,
                ExrSampleType = ParseExrPrecision(parse.GetValue(exrType), parse.GetValue(linear)),
                CommandLine = CommandLineText.Of(parse),
                StatsJson = parse.GetValue(stats),
                Width = parse.GetValue(width),
                Height = parse.GetValue(height),
                SamplesPerPixel = parse.GetValue(spp),
                Seed = parse.GetValue(seed),
                CameraModel = parse.GetValue(camera) is { } model ? ParseCameraModel(model) : null,
                Quality = parse.GetValue(quality),
                Threads = parse.GetValue(threads),
                ToneCurve = parse.GetValue(tone),
                Backend = ParseBackend(parse.GetValue(backend)!),
                TimeBudgetSeconds = parse.GetValue(budget),
                DebugPixels = Array.ConvertAll(parse.GetValue(debugPixel) ?? [], p => (p.X, p.Y)),
                OverlayPng = parse.GetValue(overlay),
                Polylines = parse.GetValue(polylines),
                Research = new ResearchModeConfig
                {
                    Enabled = parse.GetValue(preset) is { } p && p != ResearchPreset.Off || parse.GetValue(tier) is not null,
                    Preset = parse.GetValue(preset) ?? ResearchPreset.Off,
                    Tier = parse.GetValue(tier),
                    DeterministicMode = parse.GetValue(deterministic),
                },
                Overrides = ResearchOverrideParser.Parse(parse.GetValue(set) ?? []),
                Log = parse.GetValue(quiet) ? null : line => Console.Error.WriteLine(line),
            };
            if (split.Requested(parse)) return split.Execute(parse, request, parse.GetValue(quiet), parse.GetResult(tone) is { Implicit: false },
                parse.GetValue(frames), parse.GetValue(movie));
            if (parse.GetValue(frames) is { } frameRange) return FrameSequence.Execute(request, frameRange, parse.GetValue(movie), parse.GetValue(quiet));
            if (parse.GetValue(movie) is not null) throw new UsageException("--movie assembles the frames of --frames A..B; give the frames to render.");
            return Execute(request, parse.GetValue(quiet));
        }));
        return command;
    }

    /// <summary>A pixel coordinate from --debug-pixel.</summary>
    internal readonly record struct Double2Arg(int X, int Y);

    private static Double2Arg[] ParsePixels(System.CommandLine.Parsing.ArgumentResult result)
    {
        var list = new List<Double2Arg>();
        foreach (var token in result.Tokens)
        {
            string[] parts = token.Value.Split(',');
            if (parts.Length == 2 && int.TryParse(parts[0], NumberStyles.Integer, CultureInfo.InvariantCulture, out int x)
                && int.TryParse(parts[1], NumberStyles.Integer, CultureInfo.InvariantCulture, out int y))
                list.Add(new Double2Arg(x, y));
            else result.AddError($"--debug-pixel '{token.Value}' must be two whole numbers x,y (pixel column and row, 0-based from the top left).");
        }
        return list.ToArray();
    }

    /// <summary>The sample count, or with adaptive sampling the mean a pixel took against the cap.</summary>
    private static string SamplesText(RenderOutcome o) => o.Scene.Camera.Adaptive.Enabled
        ? string.Create(CultureInfo.InvariantCulture, $"adaptive {System.Linq.Enumerable.Average(o.Film.SampleCount):F1} spp on average (cap {o.Scene.Camera.SamplesPerPixel})")
        : $"{o.Scene.Camera.SamplesPerPixel} spp";

    private static XPrimeRay.RendererCore.Scene.CameraModelKind ParseCameraModel(string text) =>
        XPrimeRay.RendererCore.CameraModel.FilmCamera.Parse(text)
        ?? throw new UsageException($"--camera '{text}' is not a camera model; use one of: {XPrimeRay.RendererCore.CameraModel.FilmCamera.Names}.");

    private static XPrimeRay.RendererCore.RenderBackends.BackendMode ParseBackend(string text)
    {
        try { return XPrimeRay.RendererCore.RenderBackends.BackendSelector.Parse(text); }
        catch (FormatException e) { throw new UsageException(e.Message); }
    }

    /// <summary>The EXR radiance precision; given without an .exr --linear image it would change nothing, so it is refused.</summary>
    internal static SampleType ParseExrPrecision(string? text, string? linear)
    {
        if (text is null) return SampleType.Half;
        if (linear is null || !linear.EndsWith(".exr", StringComparison.OrdinalIgnoreCase))
            throw new UsageException($"--exr-precision sets the precision of an .exr --linear image, and there is none here (--linear {linear ?? "not given"}); add --linear FILE.exr or drop --exr-precision.");
        return text.Trim().ToLowerInvariant() switch
        {
            "half" => SampleType.Half,
            "float" => SampleType.Float,
            _ => throw new UsageException($"--exr-precision '{text}' must be half or float."),
        };
    }

    /// <summary>NAME=FILE pairs, and the NAMEs given alone (stored in the .exr/.fits only) in <paramref name="embedded"/>.</summary>
    internal static Dictionary<string, string> ParseAovs(string[] items, out List<string> embedded)
    {
        var map = new Dictionary<string, string>(StringComparer.Ordinal);
        embedded = [];
        foreach (string item in items)
        {
            int eq = item.IndexOf('=');
            if (eq < 0 && item.Length > 0)
            {
                if (embedded.Contains(item) || map.ContainsKey(item)) throw new UsageException($"--aov {item} is given twice.");
                embedded.Add(item);
                continue;
            }
            if (eq <= 0 || eq == item.Length - 1) throw new UsageException($"--aov '{item}' must look like NAME=FILE.npy, or NAME alone to store it in an .exr/.fits --linear image (names: {string.Join(", ", AovWriter.Names.Keys)}).");
            string name = item[..eq], path = item[(eq + 1)..];
            if (embedded.Contains(name) || !map.TryAdd(name, path)) throw new UsageException($"--aov {name} is given twice.");
        }
        return map;
    }

    private static int Execute(RenderRequest request, bool quiet)
    {
        using var cancel = new CancellationTokenSource();
        ConsoleCancelEventHandler onCancel = (_, e) => { e.Cancel = true; cancel.Cancel(); };
        Console.CancelKeyPress += onCancel;
        try
        {
            var progress = new ProgressReporter();
            var task = Task.Run(() => HeadlessRenderer.Run(request, progress, cancel.Token));
            progress.Follow(task, "rendering " + Path.GetFileNameWithoutExtension(request.ScenePath), quiet);
            RenderOutcome outcome = task.GetAwaiter().GetResult();
            if (!quiet) PrintSummary(outcome, request);
            if (cancel.IsCancellationRequested) return ExitCodes.Interrupted;
            if (outcome.Violations.Count > 0 && outcome.Config?.StrictInvariants == true) return ExitCodes.InvariantFailed;
            return ExitCodes.Ok;
        }
        finally { Console.CancelKeyPress -= onCancel; }
    }

    /// <summary>How many rays ran several per SIMD register (XPRIMERAY_RAY_LANES switches it), empty where none did.</summary>
    private static string LanesText(XPrimeRay.RendererCore.Telemetry.RenderStats s) =>
        s.LaneRays > 0 ? string.Create(CultureInfo.InvariantCulture, $" ({s.LaneRays} in {XPrimeRay.RendererCore.Film.RayLaneSwitch.Width}-ray lanes)") : "";

    private static void PrintSummary(RenderOutcome o, RenderRequest request)
    {
        var s = o.Stats;
        var inv = CultureInfo.InvariantCulture;
        if (!o.OutputsWritten)
        {
            Console.Error.WriteLine("interrupted before any row was finished: nothing was written, existing files are as they were.");
            return;
        }
        if (!o.Complete)
        {
            string why = request.TimeBudgetSeconds is { } b ? string.Create(inv, $"time budget of {b:G} s reached") : "interrupted";
            Console.Error.WriteLine(string.Create(inv,
                $"{why}: {o.SamplePassesDone}/{o.Scene.Camera.SamplesPerPixel} sample passes complete, {o.Film.RowsDone}/{o.Film.Height} rows have at least one sample; the image written is valid."));
        }
        foreach (var v in o.Violations) Console.Error.WriteLine($"{(o.Config?.StrictInvariants == true ? "error" : "warning")}: invariant '{v.Check}' failed: {v.Detail}");
        Console.Error.WriteLine(string.Create(inv,
            $"rendered {o.Scene.Name}: {o.Film.Width}x{o.Film.Height}, {SamplesText(o)}, rows {o.Film.RowsDone}/{o.Film.Height} in {o.WallSeconds:F2} s — {s.Rays} rays{LanesText(s)}, {s.Steps} steps, {s.Segments} segments, {s.Hits} hits"));
        if (s.Pass2Summary is { } pass2) Console.Error.WriteLine(pass2);
        if (o.NanPixels > 0) Console.Error.WriteLine($"warning: {o.NanPixels} pixels had NaN radiance and were written black.");
        foreach (string f in o.WrittenFiles) Console.Error.WriteLine($"wrote {f}");
    }
}
