using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Animation;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.Cli.Commands;

/// <summary>
/// <c>render SCENE --frames A..B [--movie OUT.mp4]</c>: renders frames A..B of an animated scene, each exactly as a
/// still render of the scene with its tracks' values at that frame, to numbered files (<see cref="FramePattern"/>), with
/// progress across the whole sequence; then, on request, assembles the PNGs into a movie with ffmpeg.
/// </summary>
internal static class FrameSequence
{
    public static int Execute(RenderRequest template, string framesText, string? movie, bool quiet)
    {
        (FrameRange range, AnimationDesc animation) = Sequence(template, framesText);
        string? ffmpeg = movie is null ? null : MovieTool(movie, template.OutputPng, range);

        using var cancel = new CancellationTokenSource();
        ConsoleCancelEventHandler onCancel = (_, e) => { e.Cancel = true; cancel.Cancel(); };
        Console.CancelKeyPress += onCancel;
        try
        {
            var clock = Stopwatch.StartNew();
            int code = ExitCodes.Ok;
            for (int f = range.First; f <= range.Last; f++)
            {
                int index = f - range.First + 1;
                RenderRequest request = ForFrame(template, f) with { Log = f == range.First ? template.Log : null };
                var progress = new ProgressReporter();
                var task = Task.Run(() => HeadlessRenderer.Run(request, progress, cancel.Token));
                progress.Follow(task, $"frame {f} ({index}/{range.Count})", quiet);
                RenderOutcome outcome = task.GetAwaiter().GetResult();
                if (cancel.IsCancellationRequested)
                {
                    if (!quiet) Console.Error.WriteLine($"interrupted in frame {f}: frames {range.First}..{f - 1} are complete{(outcome.OutputsWritten ? $", frame {f} is partial" : "")}.");
                    return ExitCodes.Interrupted;
                }
                if (outcome.Violations.Count > 0 && outcome.Config?.StrictInvariants == true) code = ExitCodes.InvariantFailed;
                foreach (var v in outcome.Violations) Console.Error.WriteLine($"{(outcome.Config?.StrictInvariants == true ? "error" : "warning")}: frame {f}: invariant '{v.Check}' failed: {v.Detail}");
                if (!quiet)
                {
                    double elapsed = clock.Elapsed.TotalSeconds, left = elapsed / index * (range.Count - index);
                    Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
                        $"frame {f} ({index}/{range.Count}, {100.0 * index / range.Count:F0} %): wrote {string.Join(", ", outcome.WrittenFiles)} — {elapsed:F1} s elapsed, about {left:F0} s left"));
                }
            }
            if (ffmpeg is not null) Assemble(ffmpeg, movie!, template.OutputPng, range, animation.FramesPerSecond, quiet);
            return code;
        }
        finally { Console.CancelKeyPress -= onCancel; }
    }

    /// <summary>
    /// <c>render … --split frames --task-index I --task-count N [--frames A..B]</c>: renders part I's block of the frames
    /// (<see cref="FramePartRenderer"/>) exactly as <see cref="Execute"/> renders each, and writes the part's manifest.
    /// </summary>
    public static int ExecutePart(RenderRequest template, string? framesText, TaskSlot slot, bool quiet)
    {
        (FrameRange sequence, AnimationDesc animation) = Sequence(template, framesText);
        using var cancel = new CancellationTokenSource();
        ConsoleCancelEventHandler onCancel = (_, e) => { e.Cancel = true; cancel.Cancel(); };
        Console.CancelKeyPress += onCancel;
        try
        {
            FrameRange mine = FramePartRenderer.FramesOf(slot.Index, slot.Count, sequence);
            var clock = Stopwatch.StartNew();
            int code = ExitCodes.Ok, done = 0;
            RenderOutcome Render(RenderRequest request)
            {
                int f = request.Frame!.Value;
                done++;
                var progress = new ProgressReporter();
                var task = Task.Run(() => HeadlessRenderer.Run(request with { Log = null }, progress, cancel.Token));
                progress.Follow(task, $"part {slot.Index + 1}/{slot.Count}, frame {f} ({done}/{mine.Count})", quiet);
                RenderOutcome outcome = task.GetAwaiter().GetResult();
                if (outcome.Violations.Count > 0 && outcome.Config?.StrictInvariants == true) code = ExitCodes.InvariantFailed;
                foreach (var v in outcome.Violations) Console.Error.WriteLine($"{(outcome.Config?.StrictInvariants == true ? "error" : "warning")}: frame {f}: invariant '{v.Check}' failed: {v.Detail}");
                if (!quiet && !cancel.IsCancellationRequested)
                    Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
                        $"frame {f} ({done}/{mine.Count} of part {slot.Index + 1}/{slot.Count}): wrote {string.Join(", ", outcome.WrittenFiles)} — {clock.Elapsed.TotalSeconds:F1} s elapsed"));
                return outcome;
            }
            FramePartOutcome part = FramePartRenderer.Run(template, sequence, animation.FramesPerSecond, slot, f => ForFrame(template, f), Render, cancel.Token);
            if (part.Interrupted)
            {
                if (!quiet) Console.Error.WriteLine($"interrupted: part {slot.Index} (frames {part.Frames}) has no manifest yet; run the same command again to render it.");
                return ExitCodes.Interrupted;
            }
            if (!quiet && !part.Skipped)
                Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
                    $"rendered part {slot.Index} of {slot.Count} (frames {part.Frames} of {sequence}) of {Path.GetFileName(template.ScenePath)} in {part.WallSeconds:F2} s\nwrote {part.Paths.Manifest}"));
            return code;
        }
        finally { Console.CancelKeyPress -= onCancel; }
    }

    /// <summary>
    /// The frames to render (<paramref name="framesText"/>, or the scene's whole shot when null) and the scene's animation,
    /// with every output path checked for numbering.
    /// </summary>
    private static (FrameRange Range, AnimationDesc Animation) Sequence(RenderRequest template, string? framesText)
    {
        FrameRange? given = null;
        if (framesText is not null) given = FrameRange.Parse(framesText, out string? problem) ?? throw new UsageException(problem!);
        if (template.OutputPng == RenderRequest.StandardOutput)
            throw new UsageException("--frames writes one PNG per frame, not a stream: give -o a file name such as shot.png (frames shot.0001.png, …) or shot.###.png.");
        if (template.ScenePath.EndsWith(".tscn", StringComparison.OrdinalIgnoreCase))
            throw new UsageException($"--frames needs a scene file with an \"animation\"; '{template.ScenePath}' is a Godot scene, which has none.");
        AnimationDesc animation = SceneFileLoader.ReadAnimation(template.ScenePath, SceneLoading.Options)
            ?? throw new UsageException($"--frames needs an animated scene, but '{template.ScenePath}' has no \"animation\" (docs/SCENE_FORMAT.md, Animation); render it without --frames.");
        FrameRange range = given ?? new FrameRange(animation.FirstFrame, animation.LastFrame);
        if (range.First < animation.FirstFrame || range.Last > animation.LastFrame)
            throw new UsageException($"--frames {range} reaches outside the scene's frames {animation.FirstFrame}..{animation.LastFrame}.");
        foreach (string path in Outputs(template))
            try { FramePattern.Apply(path, range.First); }
            catch (ArgumentException e) { throw new UsageException(e.Message); }
        return (range, animation);
    }

    /// <summary>The request of frame <paramref name="frame"/>: every output path numbered by <see cref="FramePattern"/>.</summary>
    internal static RenderRequest ForFrame(RenderRequest r, int frame)
    {
        string? Number(string? path) => path is null ? null : FramePattern.Apply(path, frame);
        return r with
        {
            Frame = frame,
            OutputPng = FramePattern.Apply(r.OutputPng, frame),
            OutputLinear = Number(r.OutputLinear),
            OverlayPng = Number(r.OverlayPng),
            Polylines = Number(r.Polylines),
            StatsJson = Number(r.StatsJson),
            Aovs = r.Aovs.ToDictionary(a => a.Key, a => FramePattern.Apply(a.Value, frame), StringComparer.Ordinal),
        };
    }

    private static IEnumerable<string> Outputs(RenderRequest r) =>
        new[] { r.OutputPng, r.OutputLinear, r.OverlayPng, r.Polylines, r.StatsJson }.OfType<string>().Concat(r.Aovs.Values);

    /// <summary>ffmpeg's path, checked before any frame is rendered; a clear error when the movie cannot be made.</summary>
    internal static string MovieTool(string movie, string png, FrameRange range)
    {
        string ffmpeg = MovieTool(movie);
        CheckPadding(png, range);
        return ffmpeg;
    }

    /// <summary>The frame numbers fit the PNG name's padding, as ffmpeg's sequence pattern needs.</summary>
    internal static void CheckPadding(string png, FrameRange range)
    {
        if (!FramePattern.FitsPadding(png, range.Last))
            throw new UsageException($"frame {range.Last} has more digits than the padding of '{png}', so ffmpeg cannot read the sequence; mark a wider place with #s (shot.#######.png).");
    }

    /// <summary>ffmpeg's path for a movie named <paramref name="movie"/> (its extension checked), or a clear error.</summary>
    internal static string MovieTool(string movie)
    {
        if (!movie.EndsWith(".mp4", StringComparison.OrdinalIgnoreCase))
            throw new UsageException($"--movie '{movie}' must end in .mp4 (H.264, which every player reads).");
        return Which("ffmpeg") ?? throw new UsageException(
            "--movie assembles the frames with ffmpeg, which is not installed (on Debian: apt-get install ffmpeg). " +
            "Install it, or render without --movie and assemble the numbered PNGs with any video tool.");
    }

    private static string? Which(string name) =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries)
            .Select(d => Path.Combine(d, name)).FirstOrDefault(File.Exists);

    internal static void Assemble(string ffmpeg, string movie, string png, FrameRange range, double fps, bool quiet)
    {
        // H.264 in yuv420p needs even sides: pad an odd film by one black row or column instead of scaling it.
        var psi = new ProcessStartInfo(ffmpeg) { RedirectStandardError = true, RedirectStandardOutput = true, UseShellExecute = false };
        foreach (string a in new[]
        {
            "-nostdin", "-v", "error", "-y", "-framerate", fps.ToString("R", CultureInfo.InvariantCulture), "-start_number", range.First.ToString(CultureInfo.InvariantCulture),
            "-i", FramePattern.FfmpegPattern(png), "-frames:v", range.Count.ToString(CultureInfo.InvariantCulture),
            "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", movie,
        }) psi.ArgumentList.Add(a);
        using var p = Process.Start(psi) ?? throw new OutputException($"cannot start {ffmpeg}.");
        var stdout = p.StandardOutput.ReadToEndAsync();
        string stderr = p.StandardError.ReadToEnd();
        p.WaitForExit();
        _ = stdout.Result;
        if (p.ExitCode != 0) throw new OutputException($"ffmpeg could not assemble '{movie}' (exit {p.ExitCode}): {stderr.Trim()}");
        if (!quiet) Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture, $"wrote {movie} ({range.Count} frames at {fps:G} fps)"));
    }
}
