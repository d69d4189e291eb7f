using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.RegularExpressions;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// <c>farm k8s</c>'s manifest, checked by hand against the batch/v1 Job schema (no Kubernetes API server here: the field
/// names, types and rules below are the ones of the Job API reference), then executed: each container command is run as
/// its pod would run it (JOB_COMPLETION_INDEX set per index) and the merge Job's output compared with a local render.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class KubernetesJobsTests
{
    /// <summary>batch/v1 JobSpec's fields (Kubernetes 1.31 API reference).</summary>
    private static readonly HashSet<string> JobSpecFields =
    [
        "activeDeadlineSeconds", "backoffLimit", "backoffLimitPerIndex", "completionMode", "completions", "managedBy", "manualSelector",
        "maxFailedIndexes", "parallelism", "podFailurePolicy", "podReplacementPolicy", "selector", "successPolicy", "suspend", "template",
        "ttlSecondsAfterFinished",
    ];

    private static readonly Regex Dns1123Label = new("^[a-z0-9]([-a-z0-9]*[a-z0-9])?$");

    private static JsonElement Manifest(OutputFolder dir, int tasks, int? parallelism = null)
    {
        string[] extra = parallelism is { } p ? ["--parallelism", $"{p}"] : [];
        CliResult r = CliRunner.Run(["farm", "k8s", BundledScenesCopy(dir), "--tasks", $"{tasks}", "-o", dir.File("film.png"), "--image", "registry.example/xprimeray:1",
            "--claim", "films", "--mount", dir.Path, "--linear", dir.File("film.pfm"), "--width", "24", "--height", "14", "--spp", "2", .. extra]);
        Assert.True(r.ExitCode == 0, r.ToString());
        using var doc = JsonDocument.Parse(r.StdOut);
        return doc.RootElement.Clone();
    }

    /// <summary>The scene copied under the mount (pods only see the claim).</summary>
    private static string BundledScenesCopy(OutputFolder dir)
    {
        string path = dir.File("kerr-disk.json");
        if (!File.Exists(path)) File.Copy(BundledScenes.Scene("kerr-disk"), path);
        return path;
    }

    [Fact]
    public void TheManifestIsAnIndexedJobAndAMergeJobOfTheJobSchema()
    {
        using var dir = new OutputFolder();
        JsonElement list = Manifest(dir, tasks: 4, parallelism: 2);
        Assert.Equal("v1", list.GetProperty("apiVersion").GetString());
        Assert.Equal("List", list.GetProperty("kind").GetString());
        JsonElement[] jobs = list.GetProperty("items").EnumerateArray().ToArray();
        Assert.Equal(2, jobs.Length);
        foreach (JsonElement job in jobs) CheckJob(job);

        JsonElement render = jobs[0].GetProperty("spec");
        Assert.Equal("Indexed", render.GetProperty("completionMode").GetString());
        Assert.Equal(4, render.GetProperty("completions").GetInt32());
        Assert.Equal(2, render.GetProperty("parallelism").GetInt32());
        JsonElement merge = jobs[1].GetProperty("spec");
        Assert.False(merge.TryGetProperty("completionMode", out _));
        Assert.Equal(1, merge.GetProperty("completions").GetInt32());
        Assert.Contains("merge", Command(jobs[1]));
    }

    private static void CheckJob(JsonElement job)
    {
        Assert.Equal("batch/v1", job.GetProperty("apiVersion").GetString());
        Assert.Equal("Job", job.GetProperty("kind").GetString());
        string name = job.GetProperty("metadata").GetProperty("name").GetString()!;
        Assert.True(name.Length <= 63 && Dns1123Label.IsMatch(name), $"job name '{name}' is not a DNS-1123 label");
        JsonElement spec = job.GetProperty("spec");
        foreach (JsonProperty field in spec.EnumerateObject()) Assert.Contains(field.Name, JobSpecFields);
        if (spec.TryGetProperty("completionMode", out JsonElement mode)) Assert.Contains(mode.GetString(), new[] { "NonIndexed", "Indexed" });
        Assert.Equal(JsonValueKind.Number, spec.GetProperty("completions").ValueKind);
        Assert.True(spec.GetProperty("completions").GetInt32() >= 1);
        Assert.True(spec.GetProperty("parallelism").GetInt32() >= 1);
        Assert.True(spec.GetProperty("backoffLimit").GetInt32() >= 0);
        JsonElement pod = spec.GetProperty("template").GetProperty("spec");
        // A Job's pods must not restart in place forever: Never or OnFailure only.
        Assert.Contains(pod.GetProperty("restartPolicy").GetString(), new[] { "Never", "OnFailure" });
        var volumes = pod.GetProperty("volumes").EnumerateArray().Select(v => v.GetProperty("name").GetString()).ToHashSet();
        foreach (JsonElement c in pod.GetProperty("containers").EnumerateArray())
        {
            Assert.Matches(Dns1123Label, c.GetProperty("name").GetString()!);
            Assert.False(string.IsNullOrEmpty(c.GetProperty("image").GetString()));
            Assert.All(c.GetProperty("command").EnumerateArray(), w => Assert.Equal(JsonValueKind.String, w.ValueKind));
            foreach (JsonElement m in c.GetProperty("volumeMounts").EnumerateArray()) Assert.Contains(m.GetProperty("name").GetString(), volumes);
            foreach (JsonElement e in c.GetProperty("env").EnumerateArray()) Assert.Equal(JsonValueKind.String, e.GetProperty("value").ValueKind);
        }
    }

    private static string[] Command(JsonElement job) =>
        job.GetProperty("spec").GetProperty("template").GetProperty("spec").GetProperty("containers")[0].GetProperty("command")
            .EnumerateArray().Select(w => w.GetString()!).ToArray();

    [Fact]
    public void RunningEachPodsCommandAndTheMergeGivesTheLocalRenderBytes()
    {
        using var dir = new OutputFolder();
        JsonElement[] jobs = Manifest(dir, tasks: 3).GetProperty("items").EnumerateArray().ToArray();
        string[] render = Command(jobs[0]), merge = Command(jobs[1]);
        Assert.Equal("xprimeray", render[0]);
        // The one-machine render of the command the pods run (its PNG records that command line, less the split options).
        CliResult one = CliRunner.Run(["render", BundledScenesCopy(dir), "-o", dir.File("film.png"), "--threads", "1", "--width", "24", "--height", "14", "--spp", "2"]);
        Assert.True(one.ExitCode == 0, one.ToString());
        byte[] expectedPng = File.ReadAllBytes(dir.File("film.png"));
        File.Delete(dir.File("film.png"));
        CliResult linear = CliRunner.Run(["render", BundledScenesCopy(dir), "-o", dir.File("one.png"), "--linear", dir.File("one.pfm"), "--width", "24", "--height", "14", "--spp", "2", "-q"]);
        Assert.True(linear.ExitCode == 0, linear.ToString());
        for (int index = 0; index < 3; index++)
        {
            // What the Indexed Job controller gives pod `index`, plus the env the manifest sets.
            Environment.SetEnvironmentVariable("JOB_COMPLETION_INDEX", $"{index}");
            try
            {
                CliResult r = CliRunner.Run(render[1..]);
                Assert.True(r.ExitCode == 0, r.ToString());
            }
            finally { Environment.SetEnvironmentVariable("JOB_COMPLETION_INDEX", null); }
        }
        CliResult m = CliRunner.Run(merge[1..]);
        Assert.True(m.ExitCode == 0, m.ToString());

        Assert.Equal(expectedPng, File.ReadAllBytes(dir.File("film.png")));
        Assert.Equal(File.ReadAllBytes(dir.File("one.pfm")), File.ReadAllBytes(dir.File("film.pfm")));
    }

    [Theory]
    [InlineData(new[] { "--threads", "4" }, "use --cpus-per-task")]
    [InlineData(new[] { "--widht", "4" }, "do not parse as render's")]
    [InlineData(new[] { "--parallelism", "9" }, "--parallelism must be in 1..3")]
    [InlineData(new[] { "--height", "2" }, "more than the film's 2 rows")]
    [InlineData(new[] { "--split", "samples", "--spp", "2" }, "at most 2 sample parts")]
    [InlineData(new[] { "--set", "metric.spin=3" }, "naked singularity")]
    public void BadFarmOptionsAreRefused(string[] extra, string message)
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run(["farm", "k8s", BundledScenesCopy(dir), "--tasks", "3", "-o", dir.File("film.png"), "--image", "i", "--claim", "c", "--mount", dir.Path, .. extra]);
        Assert.Equal(2, r.ExitCode);
        Assert.Contains(message, r.StdErr);
    }

    [Fact]
    public void PathsOutsideTheClaimAreRefused()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run(["farm", "k8s", BundledScenesCopy(dir), "--tasks", "2", "-o", "/elsewhere/film.png", "--image", "i", "--claim", "c", "--mount", dir.Path]);
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("is not under --mount", r.StdErr);
    }
}
