using System;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// <c>farm slurm</c> end to end on a real Slurm: a single-node cluster started inside the test runs the generated script's
/// 4-task array of a Kerr scene and its dependent merge; the merged PNG and PFM must equal a local render's bytes; a
/// frames array of the turning-disk shot must give the local sequence's frames byte for byte.
/// Skips, saying why, where Slurm is not installed or cannot start (not root, no munge).
/// </summary>
[Collection(ConsoleCollection.Name)]
public class SlurmClusterTests
{
    private static readonly string[] Settings = ["--width", "32", "--height", "20", "--spp", "2"];

    [SkippableFact]
    public void AFourTaskArrayAndItsMergeGiveTheLocalRenderBytes()
    {
        using var cluster = SingleNodeSlurm.Start(out string whyNot);
        Skip.If(cluster is null, "no Slurm cluster could be started here: " + whyNot);
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        string dotnet = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";
        string dll = Path.Combine(AppContext.BaseDirectory, "xprimeray.dll");
        string script = dir.File("submit.sh");
        CliResult farm = CliRunner.Run(["farm", "slurm", scene, "--tasks", "4", "-o", Path.Combine(dir.Path, "out", "film.png"), "--linear", Path.Combine(dir.Path, "out", "film.pfm"),
            "--script", script, "--program", dotnet, "--program", dll, .. Settings]);
        Assert.True(farm.ExitCode == 0, farm.ToString());

        // The one-machine render of the command each task runs (SLURM_CPUS_PER_TASK = 1): the PNG records that command line.
        Directory.CreateDirectory(Path.Combine(dir.Path, "out"));
        CliResult single = CliRunner.Run(["render", scene, "-o", Path.Combine(dir.Path, "out", "film.png"), "--threads", "1", .. Settings, "-q"]);
        Assert.True(single.ExitCode == 0, single.ToString());
        byte[] expectedPng = File.ReadAllBytes(Path.Combine(dir.Path, "out", "film.png"));
        File.Delete(Path.Combine(dir.Path, "out", "film.png"));

        var (code, output) = cluster!.Run("/bin/bash", script);
        Assert.True(code == 0, output);
        string mergeId = output.Trim().Split(' ').Last();
        string state = cluster.WaitForJob(mergeId, TimeSpan.FromMinutes(4));
        Assert.True(state == "COMPLETED", $"merge job {mergeId}: {state}\n{output}{cluster.Tail("slurmd.log")}\n" +
            string.Join("\n", Directory.GetFiles(Path.Combine(dir.Path, "out"), "*.log").Select(f => $"--- {f} ---\n{File.ReadAllText(f)}")));
        Assert.Equal(4, Directory.GetFiles(Path.Combine(dir.Path, "out"), "film.part*of0004.json").Length);

        CliResult one = CliRunner.Run(["render", scene, "-o", dir.File("one.png"), "--linear", dir.File("one.pfm"), .. Settings, "-q"]);
        Assert.True(one.ExitCode == 0, one.ToString());
        Assert.Equal(expectedPng, File.ReadAllBytes(Path.Combine(dir.Path, "out", "film.png")));
        Assert.Equal(File.ReadAllBytes(dir.File("one.pfm")), File.ReadAllBytes(Path.Combine(dir.Path, "out", "film.pfm")));
    }

    [SkippableFact]
    public void AFramesArrayAndItsMergeGiveTheLocalSequenceBytes()
    {
        using var cluster = SingleNodeSlurm.Start(out string whyNot);
        Skip.If(cluster is null, "no Slurm cluster could be started here: " + whyNot);
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-spiral-shot");
        string dotnet = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";
        string dll = Path.Combine(AppContext.BaseDirectory, "xprimeray.dll");
        string script = dir.File("submit.sh"), output = Path.Combine(dir.Path, "out", "film.png");
        string[] film = ["--width", "16", "--height", "12"];
        CliResult farm = CliRunner.Run(["farm", "slurm", scene, "--tasks", "3", "--split", "frames", "--frames", "1..5", "-o", output,
            "--script", script, "--program", dotnet, "--program", dll, .. film]);
        Assert.True(farm.ExitCode == 0, farm.ToString());

        // The one-machine sequence of the command each task runs (SLURM_CPUS_PER_TASK = 1), less its split options.
        string one = Directory.CreateDirectory(dir.File("one")).FullName;
        Directory.CreateDirectory(Path.Combine(dir.Path, "out"));
        CliResult single = CliRunner.Run(["render", scene, "-o", output, "--threads", "1", "--frames", "1..5", .. film, "-q"]);
        Assert.True(single.ExitCode == 0, single.ToString());
        foreach (string f in Directory.GetFiles(Path.Combine(dir.Path, "out"), "film.*.png")) File.Move(f, Path.Combine(one, Path.GetFileName(f)));

        var (code, log) = cluster!.Run("/bin/bash", script);
        Assert.True(code == 0, log);
        string mergeId = log.Trim().Split(' ').Last();
        string state = cluster.WaitForJob(mergeId, TimeSpan.FromMinutes(4));
        Assert.True(state == "COMPLETED", $"merge job {mergeId}: {state}\n{log}{cluster.Tail("slurmd.log")}\n" +
            string.Join("\n", Directory.GetFiles(Path.Combine(dir.Path, "out"), "*.log").Select(f => $"--- {f} ---\n{File.ReadAllText(f)}")));
        Assert.Equal(3, Directory.GetFiles(Path.Combine(dir.Path, "out"), "film.part*of0003.json").Length);
        Assert.Equal(5, Directory.GetFiles(one).Length);
        foreach (string f in Directory.GetFiles(one))
            Assert.Equal(File.ReadAllBytes(f), File.ReadAllBytes(Path.Combine(dir.Path, "out", Path.GetFileName(f))));
    }

    [SkippableFact]
    public void AnEmittedSweepRendersOnePointPerArrayTask()
    {
        using var cluster = SingleNodeSlurm.Start(out string whyNot);
        Skip.If(cluster is null, "no Slurm cluster could be started here: " + whyNot);
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        string dotnet = Environment.GetEnvironmentVariable("DOTNET_HOST_PATH") ?? "dotnet";
        string dll = Path.Combine(AppContext.BaseDirectory, "xprimeray.dll");
        string sweep = Path.Combine(dir.Path, "sweep");
        CliResult emit = CliRunner.Run(["sweep", scene, "--vary", "metric.spin=0,0.9", "--vary", "camera.inclination=40,80", "--out", sweep, "--width", "16", "--height", "12",
            "--emit", "slurm", "--job-file", dir.File("sweep.sh"), "--program", dotnet, "--program", dll, "-q"]);
        Assert.True(emit.ExitCode == 0, emit.ToString());
        var (code, output) = cluster!.Run("/bin/bash", dir.File("sweep.sh"));
        Assert.True(code == 0, output);
        string arrayId = output.Trim().Split(' ')[2];
        string state = cluster.WaitForJob(arrayId, TimeSpan.FromMinutes(4));
        Assert.True(state == "COMPLETED", $"array {arrayId}: {state}\n" + string.Join("\n", Directory.GetFiles(sweep, "*.log").Select(f => $"--- {f} ---\n{File.ReadAllText(f)}")));
        string[] lines = File.ReadAllLines(Path.Combine(sweep, "index.csv"));
        int hash = Array.IndexOf(lines[0].Split(','), "config_hash");
        Assert.Equal(5, lines.Length);
        foreach (string line in lines.Skip(1))
        {
            string[] row = line.Split(',');
            // Each task rendered its own point: the image carries the index row's configuration hash.
            Assert.Equal(row[hash], PngText.Read(Path.Combine(sweep, row[1]))["xprimeray.config_hash"]);
        }
    }
}
