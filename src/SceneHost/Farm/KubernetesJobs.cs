using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using System.Text.Json;
using System.Text.Json.Nodes;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>Cluster settings of the generated Kubernetes Jobs that are not render settings.</summary>
public sealed record KubernetesOptions
{
    /// <summary>The container image that has xprimeray (and the .NET runtime) in it.</summary>
    public required string Image { get; init; }
    /// <summary>The PersistentVolumeClaim shared by every pod: the scene and the outputs live on it.</summary>
    public required string Claim { get; init; }
    /// <summary>Where the claim is mounted in each container; the scene and output paths are paths under it.</summary>
    public string MountPath { get; init; } = "/data";
    /// <summary>Pods running at once (at most the task count).</summary>
    public required int Parallelism { get; init; }
    /// <summary>How long the merge pod waits for the parts before it gives up.</summary>
    public double MergeWaitSeconds { get; init; } = 86400;
}

/// <summary>
/// A Kubernetes <c>List</c> of two batch/v1 Jobs: an Indexed Job (<c>completionMode: Indexed</c>, completions = tasks),
/// whose pods read their part number from JOB_COMPLETION_INDEX, and a merge Job. Kubernetes has no dependencies between
/// Jobs, so the merge pod starts at once and waits (<c>merge --wait</c>) until every part's manifest is on the shared claim.
/// Written as JSON, which kubectl reads as it reads YAML.
/// </summary>
public static class KubernetesJobs
{
    /// <summary>A split render: the Indexed Job renders the parts, the merge Job waits for them and merges.</summary>
    public static string Write(FarmJob job, KubernetesOptions options) =>
        WriteIndexed(job.Name, job.Tasks, job.CpusPerTask, options, job.RenderCommand(job.CpusPerTask.ToString(CultureInfo.InvariantCulture)),
            job.MergeCommand(options.MergeWaitSeconds));

    /// <summary>An Indexed Job of <paramref name="tasks"/> runs of <paramref name="taskCommand"/> and an optional merge Job.</summary>
    public static string WriteIndexed(string name, int tasks, int cpus, KubernetesOptions options, IReadOnlyList<string> taskCommand, IReadOnlyList<string>? afterAll)
    {
        var items = new JsonArray(Job(name + "-render", name, tasks, options, "render", taskCommand, cpus, completions: tasks, parallelism: options.Parallelism, indexed: true));
        if (afterAll is not null) items.Add(Job(name + "-merge", name, tasks, options, "merge", afterAll, 1, completions: 1, parallelism: 1, indexed: false));
        var list = new JsonObject { ["apiVersion"] = "v1", ["kind"] = "List", ["items"] = items };
        return list.ToJsonString(new JsonSerializerOptions { WriteIndented = true }) + "\n";
    }

    private static JsonObject Job(string name, string group, int tasks, KubernetesOptions options, string container, IReadOnlyList<string> command,
        int cpus, int completions, int parallelism, bool indexed)
    {
        var labels = new JsonObject { ["app.kubernetes.io/name"] = "xprimeray", ["xprimeray/render"] = group };
        var spec = new JsonObject();
        if (indexed) spec["completionMode"] = "Indexed";
        spec["completions"] = completions;
        spec["parallelism"] = parallelism;
        // A failed pod is retried (a complete part is skipped on the retry); Indexed Jobs count retries per index.
        spec["backoffLimit"] = indexed ? 3 * completions : 3;
        spec["template"] = new JsonObject
        {
            ["metadata"] = new JsonObject { ["labels"] = labels.DeepClone() },
            ["spec"] = new JsonObject
            {
                ["restartPolicy"] = "Never",
                ["containers"] = new JsonArray(new JsonObject
                {
                    ["name"] = container,
                    ["image"] = options.Image,
                    ["command"] = new JsonArray(command.Select(c => (JsonNode)JsonValue.Create(c)!).ToArray()),
                    ["env"] = new JsonArray(new JsonObject { ["name"] = TaskSlot.CountVariable, ["value"] = tasks.ToString(CultureInfo.InvariantCulture) }),
                    ["resources"] = new JsonObject { ["requests"] = new JsonObject { ["cpu"] = cpus.ToString(CultureInfo.InvariantCulture) } },
                    ["volumeMounts"] = new JsonArray(new JsonObject { ["name"] = "data", ["mountPath"] = options.MountPath }),
                }),
                ["volumes"] = new JsonArray(new JsonObject
                {
                    ["name"] = "data", ["persistentVolumeClaim"] = new JsonObject { ["claimName"] = options.Claim },
                }),
            },
        };
        return new JsonObject
        {
            ["apiVersion"] = "batch/v1", ["kind"] = "Job",
            ["metadata"] = new JsonObject { ["name"] = name, ["labels"] = labels },
            ["spec"] = spec,
        };
    }
}
