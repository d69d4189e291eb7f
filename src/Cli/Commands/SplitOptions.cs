using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Threading;
using System.Threading.Tasks;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>render</c>'s work-splitting options (--task-index, --task-count, --split) and the part render they start.</summary>
internal sealed class SplitOptions
{
    private readonly Option<int?> _index = new("--task-index") { Description = "Render only part I (0-based) of a split render; default: SLURM_ARRAY_TASK_ID or JOB_COMPLETION_INDEX. Writes OUT.partIIIIofNNNN.xpart and .json beside -o (--split frames: the part's numbered frames and the .json); `xprimeray merge` joins them.", CustomParser = r => ValueArguments.WholeNumber(r) };
    private readonly Option<int?> _count = new("--task-count") { Description = "Number of parts of a split render; default: SLURM_ARRAY_TASK_COUNT or XPRIMERAY_TASK_COUNT.", CustomParser = r => ValueArguments.WholeNumber(r) };
    private readonly Option<SplitMode?> _split = new("--split") { Description = "How a split render is cut: Tiles (bands of rows), Samples (ranges of samples per pixel) or Frames (contiguous blocks of --frames A..B, default the scene's shot; each part writes its final numbered frames).", CustomParser = r => ValueArguments.Choice<SplitMode>(r) };

    public void AddTo(Command command)
    {
        command.Options.Add(_index);
        command.Options.Add(_count);
        command.Options.Add(_split);
    }

    /// <summary>True when the command line asks for a part (any of the three options given).</summary>
    public bool Requested(ParseResult parse) =>
        parse.GetResult(_index) is not null || parse.GetResult(_count) is not null || parse.GetResult(_split) is not null;

    /// <summary>
    /// Renders the part the options and environment name, with the render's other settings; with <c>--split frames</c>,
    /// the part's share of the frames <paramref name="frames"/> (default: the scene's whole shot).
    /// </summary>
    public int Execute(ParseResult parse, RenderRequest request, bool quiet, bool tonemapGiven, string? frames, string? movie)
    {
        SplitMode mode = parse.GetValue(_split) ?? SplitMode.Tiles;
        if (mode == SplitMode.Frames)
        {
            if (movie is not null) throw new SceneHost.UsageException("--movie assembles the whole sequence, which no single part holds: give --movie OUT.mp4 to `xprimeray merge` once every part is done.");
            return FrameSequence.ExecutePart(request, frames, TaskSlot.Resolve(parse.GetValue(_index), parse.GetValue(_count), mode, TaskSlot.ProcessEnvironment), quiet);
        }
        if (frames is not null || movie is not null) throw new SceneHost.UsageException($"--frames and --movie render a sequence, and --split {mode.ToString().ToLowerInvariant()} cuts one image. Give each task its share of the frames with --split frames, or split a single frame (--task-index without --frames).");
        if (tonemapGiven) throw new SceneHost.UsageException("--tonemap shapes the merged PNG: give it to `xprimeray merge`, not to a part.");
        var slot = TaskSlot.Resolve(parse.GetValue(_index), parse.GetValue(_count), mode, TaskSlot.ProcessEnvironment);
        using var cancel = new CancellationTokenSource();
        ConsoleCancelEventHandler onCancel = (_, e) => { e.Cancel = true; cancel.Cancel(); };
        Console.CancelKeyPress += onCancel;
        try
        {
            var progress = new ProgressReporter();
            var task = Task.Run(() => PartRenderer.Run(request, slot, progress, cancel.Token));
            progress.Follow(task, string.Create(CultureInfo.InvariantCulture, $"part {slot.Index + 1}/{slot.Count} of {Path.GetFileNameWithoutExtension(request.ScenePath)}"), quiet);
            PartOutcome outcome = task.GetAwaiter().GetResult();
            if (outcome.Interrupted)
            {
                if (!quiet) Console.Error.WriteLine("interrupted: the part was not written; run the same command again to render it.");
                return ExitCodes.Interrupted;
            }
            if (!quiet && !outcome.Skipped)
            {
                var m = outcome.Manifest;
                Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
                    $"rendered part {m.TaskIndex} of {m.TaskCount} ({m.Split} {m.RangeStart}..{m.RangeEnd - 1}) of {m.Scene}: {m.Width}x{m.Height}, {m.SamplesPerPixel} spp in {outcome.WallSeconds:F2} s — {outcome.Stats.Rays} rays"));
                Console.Error.WriteLine($"wrote {outcome.Paths.Data}");
                Console.Error.WriteLine($"wrote {outcome.Paths.Manifest}");
            }
            return ExitCodes.Ok;
        }
        finally { Console.CancelKeyPress -= onCancel; }
    }
}
