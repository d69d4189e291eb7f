using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// <c>render --split frames</c> and its merge: N parts of an animated shot, each a contiguous block of the frames, give
/// every frame's PNG, PFM and AOV byte for byte as one <c>render --frames</c> of the same settings (exact equality: a part
/// renders each frame as <c>--frames</c> does and the merge copies the files); the blocks follow
/// first + ⌊i·F/N⌋ (checked against the formula, not the implementation); missing, changed and mismatched parts are
/// refused by name; complete parts are skipped; Slurm's and Kubernetes' variables pick the part; and the farm jobs run.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class FrameSplitTests
{
    private const string Scene = "kerr-spiral-shot", Frames = "2..8"; // 7 frames
    private static readonly string[] Settings = ["--width", "20", "--height", "12", "--threads", "2", "--frames", Frames];

    private static string[] Outputs(string folder) =>
        ["-o", Path.Combine(folder, "shot.png"), "--linear", Path.Combine(folder, "shot.pfm"), "--aov", $"termination={Path.Combine(folder, "term.npy")}"];

    private static CliResult Part(string folder, int index, int count, params string[] extra) =>
        CliRunner.Run(["render", BundledScenes.Scene(Scene), .. Outputs(folder), .. Settings, "--split", "frames", "--task-index", $"{index}", "--task-count", $"{count}", .. extra]);

    /// <summary>The files a one-machine <c>render --frames</c> writes with the parts' own outputs (its PNGs record that command line), then removed.</summary>
    private static Dictionary<string, byte[]> OneMachine(string folder)
    {
        CliResult r = CliRunner.Run(["render", BundledScenes.Scene(Scene), .. Outputs(folder), .. Settings]);
        Assert.True(r.ExitCode == 0, r.ToString());
        var files = Directory.GetFiles(folder).ToDictionary(f => Path.GetFileName(f), File.ReadAllBytes);
        foreach (string f in Directory.GetFiles(folder)) File.Delete(f);
        return files!;
    }

    [Fact]
    public void FramePartsMergeToTheOneMachineSequenceBytes()
    {
        using var dir = new OutputFolder();
        foreach (int n in new[] { 1, 3, 7 })
        {
            string parts = Directory.CreateDirectory(Path.Combine(dir.Path, $"parts{n}")).FullName;
            Dictionary<string, byte[]> one = OneMachine(parts);
            Assert.Equal(21, one.Count); // 7 frames × (PNG, PFM, AOV)
            for (int i = 0; i < n; i++)
            {
                CliResult r = Part(parts, i, n);
                Assert.True(r.ExitCode == 0, r.ToString());
                var m = PartManifest.Read(Path.Combine(parts, $"shot.part{i:D4}of{n:D4}.json"));
                // Contiguous blocks: part i holds frames 2 + ⌊7i/n⌋ … 2 + ⌊7(i+1)/n⌋ − 1.
                Assert.Equal((2 + 7 * i / n, 2 + 7 * (i + 1) / n), (m.RangeStart, m.RangeEnd));
                Assert.Equal(Enumerable.Range(m.RangeStart, m.RangeEnd - m.RangeStart), m.Frames!.Select(f => f.Frame));
            }
            string merged = Directory.CreateDirectory(Path.Combine(dir.Path, $"merged{n}")).FullName;
            CliResult mr = CliRunner.Run(["merge", .. Directory.GetFiles(parts, "*.json"), .. Outputs(merged), "-q"]);
            Assert.True(mr.ExitCode == 0, mr.ToString());
            var got = Directory.GetFiles(merged).ToDictionary(f => Path.GetFileName(f), File.ReadAllBytes);
            Assert.Equal(one.Keys.Order(), got.Keys.Order());
            foreach (var (name, bytes) in one) Assert.True(bytes.AsSpan().SequenceEqual(got[name]), $"{n} parts: {name} differs from the one-machine render");
        }
    }

    [SkippableFact]
    public void TheMergedMovieIsTheOneMachineMovie()
    {
        Skip.IfNot((Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator).Any(d => File.Exists(Path.Combine(d, "ffmpeg"))), "ffmpeg is not installed");
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene(Scene);
        string[] settings = ["--width", "20", "--height", "12", "--threads", "2", "--frames", Frames, "-o", dir.File("shot.png"), "-q"];
        CliResult one = CliRunner.Run(["render", scene, .. settings, "--movie", dir.File("one.mp4")]);
        Assert.True(one.ExitCode == 0, one.ToString());
        foreach (string f in Directory.GetFiles(dir.Path, "shot.*.png")) File.Delete(f);
        for (int i = 0; i < 2; i++) Assert.Equal(0, CliRunner.Run(["render", scene, .. settings, "--split", "frames", "--task-index", $"{i}", "--task-count", "2"]).ExitCode);
        CliResult m = CliRunner.Run(["merge", dir.File("shot.part0000of0002.json"), dir.File("shot.part0001of0002.json"), "-o", dir.File("shot.png"), "--movie", dir.File("merged.mp4"), "-q"]);
        Assert.True(m.ExitCode == 0, m.ToString());
        Assert.Equal(File.ReadAllBytes(dir.File("one.mp4")), File.ReadAllBytes(dir.File("merged.mp4")));
    }

    [Fact]
    public void MissingChangedAndMismatchedPartsAreRefusedByName()
    {
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir.Path, 0, 3, "-q").ExitCode);
        Assert.Equal(0, Part(dir.Path, 2, 3, "-q").ExitCode);
        string merged = Directory.CreateDirectory(Path.Combine(dir.Path, "merged")).FullName;
        CliResult missing = CliRunner.Run(["merge", .. Directory.GetFiles(dir.Path, "*.json"), "-o", Path.Combine(merged, "shot.png")]);
        Assert.Equal(2, missing.ExitCode);
        Assert.Contains("1 part of 3 missing: 1 (frames 4..5, ", missing.StdErr);
        Assert.Empty(Directory.GetFiles(merged));

        Assert.Equal(0, Part(dir.Path, 1, 3, "-q").ExitCode);
        File.WriteAllBytes(dir.File("shot.0005.png"), [1, 2, 3]);
        CliResult changed = CliRunner.Run(["merge", .. Directory.GetFiles(dir.Path, "*.json"), "-o", Path.Combine(merged, "shot.png")]);
        Assert.Equal(2, changed.ExitCode);
        Assert.Contains("frame 5's png file", changed.StdErr);
        Assert.Contains("has changed since part 1 wrote it", changed.StdErr);
        Assert.Empty(Directory.GetFiles(merged));

        // Part 1 again, now of a 16-pixel-wide film: another configuration.
        Assert.Equal(0, CliRunner.Run(["render", BundledScenes.Scene(Scene), .. Outputs(dir.Path), .. Settings.Select(a => a == "20" ? "16" : a), "--split", "frames", "--task-index", "1", "--task-count", "3", "-q"]).ExitCode);
        CliResult mismatched = CliRunner.Run(["merge", .. Directory.GetFiles(dir.Path, "*.json"), "-o", Path.Combine(merged, "shot.png")]);
        Assert.Equal(2, mismatched.ExitCode);
        Assert.Contains("does not belong to the render of", mismatched.StdErr);
        Assert.Empty(Directory.GetFiles(merged));
    }

    [Fact]
    public void ACompletePartIsSkippedAndADamagedOneRenderedAgain()
    {
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir.Path, 1, 2).ExitCode);
        string frame = dir.File("shot.0006.png");
        var written = File.GetLastWriteTimeUtc(frame);
        CliResult again = Part(dir.Path, 1, 2);
        Assert.Equal(0, again.ExitCode);
        Assert.Contains("part 1 of 2 (frames 5..8) is already complete", again.StdErr);
        Assert.Equal(written, File.GetLastWriteTimeUtc(frame));
        File.Delete(dir.File("term.0007.npy"));
        CliResult redo = Part(dir.Path, 1, 2);
        Assert.Equal(0, redo.ExitCode);
        Assert.DoesNotContain("already complete", redo.StdErr);
        Assert.True(File.Exists(dir.File("term.0007.npy")));
    }

    [Theory]
    [InlineData("SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT")]
    [InlineData("JOB_COMPLETION_INDEX", TaskSlot.CountVariable)]
    public void TheSchedulersVariablesPickThePart(string index, string count)
    {
        using var dir = new OutputFolder();
        Environment.SetEnvironmentVariable(index, "2");
        Environment.SetEnvironmentVariable(count, "4");
        try
        {
            CliResult r = CliRunner.Run(["render", BundledScenes.Scene(Scene), "-o", dir.File("shot.png"), .. Settings, "--split", "frames", "-q"]);
            Assert.True(r.ExitCode == 0, r.ToString());
        }
        finally
        {
            Environment.SetEnvironmentVariable(index, null);
            Environment.SetEnvironmentVariable(count, null);
        }
        var m = PartManifest.Read(dir.File("shot.part0002of0004.json"));
        Assert.Equal((2, 4, 5, 7), (m.TaskIndex, m.TaskCount, m.RangeStart, m.RangeEnd)); // 2 + ⌊7·2/4⌋ = 5, 2 + ⌊7·3/4⌋ = 7
        Assert.Equal(["shot.0005.png", "shot.0006.png", "shot.part0002of0004.json"], Directory.GetFiles(dir.Path).Select(Path.GetFileName).Order());
    }

    [Theory]
    [InlineData(new[] { "--task-count", "8" }, "at most 7 tasks for frames 2..8 (got 8)")]
    [InlineData(new[] { "--task-count", "2", "--movie", "m.mp4" }, "give --movie OUT.mp4 to `xprimeray merge`")]
    [InlineData(new[] { "--task-count", "2", "--stats", "s.json" }, "--stats reports one render's counters")]
    public void SettingsAFramesPartCannotHonourAreRefused(string[] args, string message)
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run(["render", BundledScenes.Scene(Scene), "-o", dir.File("shot.png"), .. Settings, "--split", "frames", "--task-index", "0", .. args]);
        Assert.Equal(2, r.ExitCode);
        Assert.Contains(message, r.StdErr);
        dir.AssertOnly([]);
    }

    [Fact]
    public void AFramesMergeRefusesEncodingOptionsItCannotApply()
    {
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir.Path, 0, 1, "-q").ExitCode);
        CliResult r = CliRunner.Run(["merge", dir.File("shot.part0000of0001.json"), "-o", dir.File("out.png"), "--tonemap", "Clamp"]);
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--tonemap shapes how a merge encodes the image", r.StdErr);
        CliResult aov = CliRunner.Run(["merge", dir.File("shot.part0000of0001.json"), "-o", dir.File("out.png"), "--aov", $"steps={dir.File("steps.npy")}"]);
        Assert.Equal(2, aov.ExitCode);
        Assert.Contains("the parts wrote no steps AOV for frame 2", aov.StdErr);
        Assert.False(File.Exists(dir.File("out.0002.png")));
    }

    [Fact]
    public void TheKubernetesFramesJobRunsToTheOneMachineBytes()
    {
        using var dir = new OutputFolder();
        string scene = dir.File(Scene + ".json");
        File.Copy(BundledScenes.Scene(Scene), scene);
        string[] render = ["--width", "20", "--height", "12"];
        CliResult farm = CliRunner.Run(["farm", "k8s", scene, "--tasks", "3", "--split", "frames", "--frames", Frames, "-o", dir.File("film.png"),
            "--linear", dir.File("film.pfm"), "--image", "i", "--claim", "c", "--mount", dir.Path, .. render]);
        Assert.True(farm.ExitCode == 0, farm.ToString());
        using var doc = JsonDocument.Parse(farm.StdOut);
        string[] Command(JsonElement job) => job.GetProperty("spec").GetProperty("template").GetProperty("spec").GetProperty("containers")[0]
            .GetProperty("command").EnumerateArray().Select(w => w.GetString()!).ToArray();
        JsonElement[] jobs = doc.RootElement.GetProperty("items").EnumerateArray().ToArray();
        string[] task = Command(jobs[0]), merge = Command(jobs[1]);
        Assert.Equal(3, jobs[0].GetProperty("spec").GetProperty("completions").GetInt32());

        // The one-machine sequence of the command the pods run (its PNGs record that command line, less the split options).
        string one = Directory.CreateDirectory(dir.File("one")).FullName;
        var plain = task[1..].ToList();
        foreach (string option in new[] { "--split", "--task-count" }) plain.RemoveRange(plain.IndexOf(option), 2);
        CliResult single = CliRunner.Run([.. plain]);
        Assert.True(single.ExitCode == 0, single.ToString());
        foreach (string f in Directory.GetFiles(dir.Path, "film.0*")) File.Move(f, Path.Combine(one, Path.GetFileName(f)));
        for (int index = 0; index < 3; index++)
        {
            Environment.SetEnvironmentVariable("JOB_COMPLETION_INDEX", $"{index}");
            Environment.SetEnvironmentVariable(TaskSlot.CountVariable, "3");
            try { Assert.Equal(0, CliRunner.Run(task[1..]).ExitCode); }
            finally
            {
                Environment.SetEnvironmentVariable("JOB_COMPLETION_INDEX", null);
                Environment.SetEnvironmentVariable(TaskSlot.CountVariable, null);
            }
        }
        CliResult m = CliRunner.Run(merge[1..]);
        Assert.True(m.ExitCode == 0, m.ToString());
        foreach (string f in Directory.GetFiles(one))
            Assert.Equal(File.ReadAllBytes(f), File.ReadAllBytes(dir.File(Path.GetFileName(f))));
        Assert.Equal(14, Directory.GetFiles(one).Length); // 7 frames × (PNG, PFM): the tasks wrote the --linear frames, the merge checked them
    }

    [Fact]
    public void FarmRefusesMoreTasksThanFramesAndFramesOptionsWithoutAFramesSplit()
    {
        using var dir = new OutputFolder();
        CliResult many = CliRunner.Run(["farm", "slurm", BundledScenes.Scene(Scene), "--tasks", "8", "--split", "frames", "--frames", Frames, "-o", dir.File("film.png")]);
        Assert.Equal(2, many.ExitCode);
        Assert.Contains("--tasks 8 is more than the 7 frames 2..8", many.StdErr);
        CliResult still = CliRunner.Run(["farm", "slurm", BundledScenes.Scene("kerr-disk"), "--tasks", "2", "--split", "frames", "-o", dir.File("film.png")]);
        Assert.Equal(2, still.ExitCode);
        Assert.Contains("has no \"animation\"", still.StdErr);
        CliResult tiles = CliRunner.Run(["farm", "slurm", BundledScenes.Scene(Scene), "--tasks", "2", "--frames", Frames, "-o", dir.File("film.png")]);
        Assert.Equal(2, tiles.ExitCode);
        Assert.Contains("--frames belongs to a --split frames job", tiles.StdErr);
    }
}
