using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// A split render as a scheduler sees it: N render tasks, each one <c>render … --split MODE --task-count N</c> whose index
/// the scheduler supplies (SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX), and one merge of the N manifests.
/// </summary>
public sealed record FarmJob
{
    /// <summary>The command that starts xprimeray where the tasks run (e.g. <c>["xprimeray"]</c> or <c>["dotnet", "/opt/xprimeray.dll"]</c>).</summary>
    public required IReadOnlyList<string> Program { get; init; }
    /// <summary>The scene and the final PNG as the tasks see them (absolute paths on a shared file system).</summary>
    public required string ScenePath { get; init; }
    public required string OutputPng { get; init; }
    public required int Tasks { get; init; }
    public SplitMode Split { get; init; } = SplitMode.Tiles;
    /// <summary>Render settings for every task (already checked by the render command's parser).</summary>
    public IReadOnlyList<string> RenderArguments { get; init; } = [];
    /// <summary>The merge's output options (--linear, --aov, --tonemap).</summary>
    public IReadOnlyList<string> MergeArguments { get; init; } = [];
    /// <summary>Worker threads per task (the scheduler's CPUs per task).</summary>
    public int CpusPerTask { get; init; } = 1;
    /// <summary>Frames split: the frames of the whole render (each task renders its block, <see cref="FramePartRenderer"/>).</summary>
    public Animation.FrameRange? Frames { get; init; }

    /// <summary>A name for jobs and logs: the PNG's stem as a DNS-1123 label (<see cref="FarmNames.Label"/>).</summary>
    public string Name => FarmNames.Label(System.IO.Path.GetFileNameWithoutExtension(OutputPng));

    /// <summary>The render task's command line, without the task index (the scheduler's environment gives it).</summary>
    public IReadOnlyList<string> RenderCommand(string threads) =>
        [.. Program, "render", ScenePath, "-o", OutputPng, "--split", Split.ToString().ToLowerInvariant(),
         "--task-count", Tasks.ToString(CultureInfo.InvariantCulture), "--threads", threads,
         .. (Frames is { } frames ? new[] { "--frames", frames.ToString() } : Array.Empty<string>()), .. RenderArguments];

    /// <summary>The manifests the N tasks write, in task order.</summary>
    public IReadOnlyList<string> Manifests => Enumerable.Range(0, Tasks).Select(i => PartPaths.For(OutputPng, i, Tasks).Manifest).ToList();

    /// <summary>The merge's command line; <paramref name="waitSeconds"/> lets it start before the tasks end.</summary>
    public IReadOnlyList<string> MergeCommand(double waitSeconds = 0) =>
        [.. Program, "merge", .. Manifests, "-o", OutputPng, .. MergeArguments,
         .. (waitSeconds > 0 ? new[] { "--wait", waitSeconds.ToString("R", CultureInfo.InvariantCulture) } : Array.Empty<string>())];
}
