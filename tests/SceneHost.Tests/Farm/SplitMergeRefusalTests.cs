using System.IO;
using System.Linq;
using System.Text.Json;
using System.Text.Json.Nodes;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>What the merge refuses and says (missing, foreign, damaged parts; inexact sample splits), and part re-runs.</summary>
[Collection(ConsoleCollection.Name)]
public class SplitMergeRefusalTests
{
    private static readonly string[] Settings = ["--width", "20", "--height", "12", "--spp", "3", "--threads", "2"];

    private static CliResult Part(OutputFolder dir, string scene, int index, int count, string mode = "tiles", params string[] extra) =>
        CliRunner.Run(["render", BundledScenes.Scene(scene), "-o", dir.File("shot.png"), "--split", mode, "--task-index", $"{index}", "--task-count", $"{count}", .. Settings, .. extra]);

    private static CliResult Merge(OutputFolder dir, params string[] manifests) =>
        CliRunner.Run(["merge", .. manifests.Select(dir.File), "-o", dir.File("merged.png")]);

    [Fact]
    public void MissingPartsAreNamedAndNothingIsWritten()
    {
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir, "luneburg", 0, 3).ExitCode);
        Assert.Equal(0, Part(dir, "luneburg", 2, 3).ExitCode);
        CliResult r = Merge(dir, "shot.part0000of0003.json", "shot.part0002of0003.json");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("1 part of 3 missing: 1 (", r.StdErr);
        Assert.Contains("shot.part0001of0003.json", r.StdErr);
        Assert.False(File.Exists(dir.File("merged.png")));
        Assert.DoesNotContain("   at ", r.StdErr);
    }

    [Fact]
    public void PartsOfAnotherConfigurationAreRefusedByField()
    {
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir, "luneburg", 0, 2).ExitCode);
        Assert.Equal(0, Part(dir, "luneburg", 1, 2, "tiles", "--seed", "99").ExitCode);
        CliResult r = Merge(dir, "shot.part0000of0002.json", "shot.part0001of0002.json");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("its configHash is", r.StdErr);
    }

    [Fact]
    public void PartsFromAMachineWithOtherCpuFeaturesAreRefused()
    {
        // A part from another kind of machine, simulated by editing its fingerprint (the one field that differs).
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir, "luneburg", 0, 2).ExitCode);
        Assert.Equal(0, Part(dir, "luneburg", 1, 2).ExitCode);
        string manifest = dir.File("shot.part0001of0002.json");
        JsonNode node = JsonNode.Parse(File.ReadAllText(manifest))!;
        node["runtime"]!["cpuFeatures"] = "sse4.1,vector128";
        File.WriteAllText(manifest, node.ToJsonString());
        CliResult r = Merge(dir, "shot.part0000of0002.json", "shot.part0001of0002.json");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("its runtime.cpuFeatures is 'sse4.1,vector128'", r.StdErr);
    }

    [Fact]
    public void ADamagedPartFileIsRefused()
    {
        using var dir = new OutputFolder();
        Assert.Equal(0, Part(dir, "luneburg", 0, 2).ExitCode);
        Assert.Equal(0, Part(dir, "luneburg", 1, 2).ExitCode);
        string data = dir.File("shot.part0001of0002.xpart");
        byte[] bytes = File.ReadAllBytes(data);
        bytes[^5] ^= 0x40; // one bit of the last section's values: the length and every header stay valid
        File.WriteAllBytes(data, bytes);
        CliResult r = Merge(dir, "shot.part0000of0002.json", "shot.part0001of0002.json");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("is damaged (its SHA-256 differs from its manifest's)", r.StdErr);
        Assert.False(File.Exists(dir.File("merged.png")));
    }

    [Fact]
    public void ACompletePartIsSkippedAndAChangedOneRenderedAgain()
    {
        using var dir = new OutputFolder();
        // The same command both times: the command line is part of the provenance the part records.
        Assert.Equal(0, Part(dir, "luneburg", 0, 2).ExitCode);
        string data = dir.File("shot.part0000of0002.xpart");
        var written = File.GetLastWriteTimeUtc(data);
        CliResult again = Part(dir, "luneburg", 0, 2);
        Assert.Equal(0, again.ExitCode);
        Assert.Contains("part 0 of 2 is already complete", again.StdErr);
        Assert.Equal(written, File.GetLastWriteTimeUtc(data));
        string before = File.ReadAllText(dir.File("shot.part0000of0002.json"));
        CliResult changed = Part(dir, "luneburg", 0, 2, "tiles", "--seed", "5");
        Assert.Equal(0, changed.ExitCode);
        Assert.DoesNotContain("already complete", changed.StdErr);
        Assert.NotEqual(before, File.ReadAllText(dir.File("shot.part0000of0002.json")));
    }

    [Fact]
    public void ASamplesSplitThatWouldOutrunTheRefinementBudgetIsRefusedWhileTilesStayExact()
    {
        // Eaton refines hundreds of segments; at 3 probes per pixel one machine runs out of budget (its stats count the
        // fallbacks), and each part, starting with full budgets, would not, so the samples merge must refuse.
        string[] tight = [.. Settings, "--set", "softgate.maxProbesPerPixel=3"];
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("eaton");
        CliResult one = CliRunner.Run(["render", scene, "-o", dir.File("one.png"), .. tight, "--stats", dir.File("one.json"), "-q"]);
        Assert.True(one.ExitCode == 0, one.ToString());
        using (var stats = JsonDocument.Parse(File.ReadAllText(dir.File("one.json"))))
            Assert.True(stats.RootElement.GetProperty("refinement").GetProperty("budget_fallbacks").GetInt64() > 0, "the budget does not bind; the test needs a tighter one");
        for (int i = 0; i < 3; i++) Assert.Equal(0, Part(dir, "eaton", i, 3, "samples", "--set", "softgate.maxProbesPerPixel=3", "-q").ExitCode);
        CliResult r = Merge(dir, "shot.part0000of0003.json", "shot.part0001of0003.json", "shot.part0002of0003.json");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("use --split tiles", r.StdErr);

        using var tiles = new OutputFolder();
        var expected = SplitRenderHarness.OneMachine(tiles, scene, "tiles", 3, tight);
        SplitRenderHarness.AssertSameBytes(expected, SplitRenderHarness.Split(tiles, scene, "tiles", 3, tight), "eaton tiles × 3 under a binding budget");
    }

    [Theory]
    [InlineData(new[] { "--split", "frames", "--task-index", "0", "--task-count", "2" }, "--frames needs an animated scene")]
    [InlineData(new[] { "--task-index", "0", "--task-count", "2", "--linear", "x.pfm" }, "give --linear to `xprimeray merge`")]
    [InlineData(new[] { "--task-index", "0", "--task-count", "2", "--frames", "1..2" }, "--frames and --movie render a sequence")]
    [InlineData(new[] { "--task-index", "0", "--task-count", "2", "--tonemap", "Clamp" }, "--tonemap shapes the merged PNG")]
    [InlineData(new[] { "--task-index", "0", "--task-count", "13" }, "at most 12 tasks")]
    [InlineData(new[] { "--split", "samples", "--task-index", "0", "--task-count", "4" }, "at most 3 tasks at 3 spp")]
    [InlineData(new[] { "--task-index", "2", "--task-count", "2" }, "must be in 0..1 for 2 parts (got 2 from --task-index)")]
    public void SettingsAPartCannotHonourAreRefused(string[] args, string message)
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run(["render", BundledScenes.Scene("luneburg"), "-o", dir.File("shot.png"), .. Settings, .. args]);
        Assert.Equal(2, r.ExitCode);
        Assert.Contains(message, r.StdErr);
        dir.AssertOnly([]);
    }
}
