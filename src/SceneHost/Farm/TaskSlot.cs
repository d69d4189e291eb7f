using System;
using System.Collections.Generic;
using System.Globalization;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>Which part of a split render this process renders: part <see cref="Index"/> of <see cref="Count"/>.</summary>
public readonly record struct TaskSlot(int Index, int Count, SplitMode Mode)
{
    /// <summary>Environment variable for the task count where the scheduler gives only the index (Kubernetes).</summary>
    public const string CountVariable = "XPRIMERAY_TASK_COUNT";

    /// <summary>
    /// The slot from the command-line values, falling back to the scheduler's environment where a value is absent:
    /// Slurm job arrays (<c>SLURM_ARRAY_TASK_ID</c> less <c>SLURM_ARRAY_TASK_MIN</c>, <c>SLURM_ARRAY_TASK_COUNT</c>),
    /// then Kubernetes Indexed Jobs (<c>JOB_COMPLETION_INDEX</c>, with the count from <see cref="CountVariable"/>).
    /// </summary>
    /// <exception cref="UsageException">A value is missing, not a whole number, or out of range; the message says where it came from.</exception>
    public static TaskSlot Resolve(int? index, int? count, SplitMode mode, Func<string, string?> environment)
    {
        (int Value, string Source)? i = index is { } fi ? (fi, "--task-index") : null;
        (int Value, string Source)? n = count is { } fc ? (fc, "--task-count") : null;
        if (i is null && Read(environment, "SLURM_ARRAY_TASK_ID") is { } slurmId)
        {
            int min = Read(environment, "SLURM_ARRAY_TASK_MIN")?.Value ?? 0;
            i = (slurmId.Value - min, min == 0 ? slurmId.Source : $"{slurmId.Source} − SLURM_ARRAY_TASK_MIN");
        }
        if (i is null) i = Read(environment, "JOB_COMPLETION_INDEX");
        n ??= Read(environment, "SLURM_ARRAY_TASK_COUNT") ?? Read(environment, CountVariable);
        if (i is null)
            throw new UsageException("a split render needs its part number: give --task-index I (0-based), or run it as a Slurm array task (SLURM_ARRAY_TASK_ID) or a Kubernetes Indexed Job pod (JOB_COMPLETION_INDEX).");
        if (n is null)
            throw new UsageException($"a split render needs the number of parts: give --task-count N (or set {CountVariable}; Slurm arrays set SLURM_ARRAY_TASK_COUNT).");
        if (n.Value.Value < 1) throw new UsageException($"the task count must be at least 1 (got {n.Value.Value} from {n.Value.Source}).");
        if (i.Value.Value < 0 || i.Value.Value >= n.Value.Value)
            throw new UsageException($"the task index must be in 0..{n.Value.Value - 1} for {n.Value.Value} parts (got {i.Value.Value} from {i.Value.Source}).");
        return new TaskSlot(i.Value.Value, n.Value.Value, mode);
    }

    /// <summary>The process environment, for <see cref="Resolve"/>.</summary>
    public static string? ProcessEnvironment(string name) => Environment.GetEnvironmentVariable(name);

    private static (int Value, string Source)? Read(Func<string, string?> environment, string name)
    {
        string? text = environment(name);
        if (string.IsNullOrWhiteSpace(text)) return null;
        if (!int.TryParse(text.Trim(), NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value))
            throw new UsageException($"environment variable {name}='{text}' is not a whole number.");
        return (value, name);
    }
}
