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
/// Skips, saying why, where Slurm is not installed or cannot start (not root, no munge). The three share one cluster.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class SlurmClusterTests(SlurmFixture slurm) : IClassFixture<SlurmFixture>
{
    private static readonly string[] Settings = ["--width", "32", "--height", "20", "--spp", "2"];

    [SkippableFact]
    public void AFourTaskArrayAndItsMergeGiveTheLocalRenderBytes()
    {
        SingleNodeSlurm? cluster = slurm.Cluster;
        Skip.If(cluster is null, "no Slurm cluster could be started here: " + slurm.WhyNot);
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        string script = dir.File("submit.sh");
        CliResult farm = CliRunner.Run(["farm", "slurm", scene, "--tasks", "4", "-o", Path.Combine(dir.Path, "out", "film.png"), "--linear", Path.Combine(dir.Path, "out", "film.pfm"),
            "--script", script, .. SingleNodeSlurm.ProgramOptions, .. Settings]);
        Assert.True(farm.ExitCode == 0, farm.ToString());

        // The one-machine render of the command each task runs (SLURM_CPUS_PER_TASK = 1): the PNG records that command line.
        Directory.CreateDirectory(Path.Combine(dir.Path, "out"));
        CliResult single = CliRunner.Run(["render", scene, "-o", Path.Combine(dir.Path, "out", "film.png"), "--threads", "1", .. Settings, "-q"]);
        Assert.True(single.ExitCode == 0, single.ToString());
        byte[] expectedPng = File.ReadAllBytes(Path.Combine(dir.Path, "out", "film.png"));
        File.Delete(Path.Combine(dir.Path, "out", "film.png"));

        cluster!.SubmitAndAwait(script, words => words.Last(), Path.Combine(dir.Path, "out")); // the merge job's id is the last word
        Assert.Equal(4, Directory.GetFiles(Path.Combine(dir.Path, "out"), "film.part*of0004.json").Length);

        CliResult one = CliRunner.Run(["render", scene, "-o", dir.File("one.png"), "--linear", dir.File("one.pfm"), .. Settings, "-q"]);
        Assert.True(one.ExitCode == 0, one.ToString());
        Assert.Equal(expectedPng, File.ReadAllBytes(Path.Combine(dir.Path, "out", "film.png")));
        Assert.Equal(File.ReadAllBytes(dir.File("one.pfm")), File.ReadAllBytes(Path.Combine(dir.Path, "out", "film.pfm")));
    }

    [SkippableFact]
    public void AFramesArrayAndItsMergeGiveTheLocalSequenceBytes()
    {
        SingleNodeSlurm? cluster = slurm.Cluster;
        Skip.If(cluster is null, "no Slurm cluster could be started here: " + slurm.WhyNot);
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-spiral-shot");
        string script = dir.File("submit.sh"), output = Path.Combine(dir.Path, "out", "film.png");
        string[] film = ["--width", "16", "--height", "12"];
        CliResult farm = CliRunner.Run(["farm", "slurm", scene, "--tasks", "3", "--split", "frames", "--frames", "1..5", "-o", output,
            "--script", script, .. SingleNodeSlurm.ProgramOptions, .. film]);
        Assert.True(farm.ExitCode == 0, farm.ToString());

        // The one-machine sequence of the command each task runs (SLURM_CPUS_PER_TASK = 1), less its split options.
        string one = Directory.CreateDirectory(dir.File("one")).FullName;
        Directory.CreateDirectory(Path.Combine(dir.Path, "out"));
        CliResult single = CliRunner.Run(["render", scene, "-o", output, "--threads", "1", "--frames", "1..5", .. film, "-q"]);
        Assert.True(single.ExitCode == 0, single.ToString());
        foreach (string f in Directory.GetFiles(Path.Combine(dir.Path, "out"), "film.*.png")) File.Move(f, Path.Combine(one, Path.GetFileName(f)));

        cluster!.SubmitAndAwait(script, words => words.Last(), Path.Combine(dir.Path, "out")); // the merge job's id is the last word
        Assert.Equal(3, Directory.GetFiles(Path.Combine(dir.Path, "out"), "film.part*of0003.json").Length);
        Assert.Equal(5, Directory.GetFiles(one).Length);
        foreach (string f in Directory.GetFiles(one))
            Assert.Equal(File.ReadAllBytes(f), File.ReadAllBytes(Path.Combine(dir.Path, "out", Path.GetFileName(f))));
    }

    [SkippableFact]
    public void AnEmittedSweepRendersOnePointPerArrayTask()
    {
        SingleNodeSlurm? cluster = slurm.Cluster;
        Skip.If(cluster is null, "no Slurm cluster could be started here: " + slurm.WhyNot);
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        string sweep = Path.Combine(dir.Path, "sweep");
        CliResult emit = CliRunner.Run(["sweep", scene, "--vary", "metric.spin=0,0.9", "--vary", "camera.inclination=40,80", "--out", sweep, "--width", "16", "--height", "12",
            "--emit", "slurm", "--job-file", dir.File("sweep.sh"), .. SingleNodeSlurm.ProgramOptions, "-q"]);
        Assert.True(emit.ExitCode == 0, emit.ToString());
        cluster!.SubmitAndAwait(dir.File("sweep.sh"), words => words[2], sweep); // sbatch prints "Submitted batch job ID"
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
