using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Text;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>Scheduler settings of the generated Slurm jobs that are not render settings.</summary>
public sealed record SlurmOptions
{
    /// <summary>sbatch --partition (null: the cluster's default).</summary>
    public string? Partition { get; init; }
    /// <summary>sbatch --time for each task, e.g. 2:00:00 (null: the partition's limit).</summary>
    public string? TimeLimit { get; init; }
    /// <summary>Further sbatch options for both jobs, e.g. --account=… (passed as given).</summary>
    public IReadOnlyList<string> Extra { get; init; } = [];
}

/// <summary>
/// A bash script that submits work to Slurm: a job array of N tasks (each reads its number from SLURM_ARRAY_TASK_ID), and
/// optionally a follow-up job that depends on the whole array (<c>--dependency=afterok</c>), so it runs only when every
/// task succeeded. Both job scripts travel inside it as here-documents, so one file is the whole submission.
/// </summary>
public static class SlurmScript
{
    /// <summary>Stands for the task's CPU count in a command line; the script puts <c>${SLURM_CPUS_PER_TASK:-1}</c> there.</summary>
    public const string Threads = "XPRIMERAY_THREADS";

    /// <summary>A split render: the array renders the parts, the dependent job merges them.</summary>
    public static string Write(FarmJob job, SlurmOptions options) =>
        WriteArray(job.Name, job.Tasks, job.CpusPerTask, job.OutputPng, options, job.RenderCommand(Threads), job.MergeCommand(),
            $"split render of {Path.GetFileName(job.ScenePath)}: {job.Tasks} array tasks ({job.Split.ToString().ToLowerInvariant()}), then a merge once all succeeded");

    /// <summary>
    /// An array of <paramref name="tasks"/> runs of <paramref name="taskCommand"/> and an optional <paramref name="afterAll"/>;
    /// logs and the output folder are named after <paramref name="outputPath"/>.
    /// </summary>
    public static string WriteArray(string name, int tasks, int cpus, string outputPath, SlurmOptions options,
        IReadOnlyList<string> taskCommand, IReadOnlyList<string>? afterAll, string description)
    {
        var inv = CultureInfo.InvariantCulture;
        string folder = Path.GetDirectoryName(outputPath) ?? ".";
        string stem = Path.Combine(folder, Path.GetFileNameWithoutExtension(outputPath));
        var common = new List<string>();
        if (options.Partition is { } p) common.Add("--partition=" + p);
        common.AddRange(options.Extra);
        var array = new List<string> { "--parsable", "--job-name=" + name, string.Create(inv, $"--array=0-{tasks - 1}"),
            string.Create(inv, $"--cpus-per-task={cpus}"), "--output=" + stem + ".task%4a.log" };
        if (options.TimeLimit is { } t) array.Add("--time=" + t);
        array.AddRange(common);

        var sb = new StringBuilder();
        sb.Append("#!/usr/bin/env bash\n");
        sb.Append("# xPRIMEray ").Append(description).Append(".\n");
        sb.Append("# Submit with: bash THIS_FILE   (needs sbatch on PATH; the paths below must be visible on every node)\n");
        sb.Append("set -euo pipefail\n");
        sb.Append("mkdir -p ").Append(ShellQuote.Word(folder)).Append('\n');
        sb.Append("array_id=$(sbatch ").Append(ShellQuote.Line(array)).Append(" <<'XPRIMERAY_TASK'\n");
        sb.Append("#!/bin/bash\nset -euo pipefail\n");
        sb.Append("# The task number comes from SLURM_ARRAY_TASK_ID; work already complete on disk is skipped.\n");
        sb.Append("exec ").Append(ShellQuote.Line(taskCommand).Replace(Threads, "\"${SLURM_CPUS_PER_TASK:-1}\"")).Append(" -q\n");
        sb.Append("XPRIMERAY_TASK\n)\n");
        sb.Append("array_id=${array_id%%;*}\n");
        if (afterAll is null)
        {
            sb.Append("echo \"submitted array $array_id (").Append(tasks.ToString(inv)).Append(" tasks)\"\n");
            return sb.ToString();
        }
        var merge = new List<string> { "--parsable", "--job-name=" + name + "-merge", "--output=" + stem + ".merge.log" };
        merge.AddRange(common);
        sb.Append("merge_id=$(sbatch ").Append(ShellQuote.Line(merge)).Append(" --dependency=afterok:\"$array_id\" <<'XPRIMERAY_MERGE'\n");
        sb.Append("#!/bin/bash\nset -euo pipefail\n");
        sb.Append("exec ").Append(ShellQuote.Line(afterAll)).Append('\n');
        sb.Append("XPRIMERAY_MERGE\n)\n");
        sb.Append("merge_id=${merge_id%%;*}\n");
        sb.Append("echo \"submitted array $array_id (").Append(tasks.ToString(inv)).Append(" tasks) and merge $merge_id\"\n");
        return sb.ToString();
    }
}
