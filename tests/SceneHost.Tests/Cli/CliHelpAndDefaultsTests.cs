using System.IO;
using System.Text.RegularExpressions;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>--help on every command, --version, and what render does when the scene or the output is not named.</summary>
[Collection(ConsoleCollection.Name)]
public class CliHelpAndDefaultsTests
{
    [Theory]
    [InlineData(new[] { "--help" }, new[] { "render", "trace", "probe", "bench", "--version" })]
    [InlineData(new[] { "render", "--help" }, new[] { "--output", "--width", "--height", "--spp", "--threads", "--seed", "--aov", "--stats", "--linear", "--tonemap", "--quiet", "path_length" })]
    [InlineData(new[] { "trace", "--help" }, new[] { "--from", "--dir", "--escape-radius", "--integrator", "--tol", "--step", "--max-steps", "--json" })]
    [InlineData(new[] { "probe", "--help" }, new[] { "--at", "--dir", "--json" })]
    [InlineData(new[] { "bench", "--help" }, new[] { "--width", "--height", "--threads", "--repeats" })]
    [InlineData(new[] { "render", "-h" }, new[] { "--output" })]
    public void HelpExitsZeroAndListsTheOptions(string[] args, string[] mentions)
    {
        CliResult r = CliRunner.Run(args);
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.Contains("Usage:", r.StdOut);
        foreach (string m in mentions) Assert.Contains(m, r.StdOut);
        Assert.Equal("", r.StdErr);
    }

    [Fact]
    public void VersionPrintsASemanticVersion()
    {
        CliResult r = CliRunner.Run("--version");
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.Matches(new Regex(@"^\d+\.\d+\.\d+\S*\s*$"), r.StdOut);
    }

    [Fact]
    public void NoCommandIsABadInputErrorThatPointsToHelp()
    {
        CliResult r = CliRunner.Run();
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains("Run 'xprimeray --help' for usage.", r.StdErr);
    }

    [Fact]
    public void RenderWithoutSceneRendersTheBundledDefault()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run("render", "-o", dir.File("default.png"), "--width", "64", "--height", "36", "-q");

        Assert.True(r.ExitCode == 0, r.ToString());
        var png = PngImage.Load(dir.File("default.png"));
        Assert.Equal((64, 36), (png.Width, png.Height));
        Assert.Equal("default", PngText.Read(dir.File("default.png"))["xprimeray.scene"]);
        Assert.Equal("default.json", PngText.Read(dir.File("default.png"))["Source"]);
    }

    [Fact]
    public void RenderWithoutOutputWritesSceneNamePngInTheCurrentFolder()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("tiny-room.json", SmallScene.Text);
        using var elsewhere = new OutputFolder();

        CliResult r = CliRunner.RunIn(elsewhere.Path, "render", scene, "-q");

        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.True(File.Exists(elsewhere.File("tiny-room.png")), r.ToString());
        Assert.Equal((16, 9), (PngImage.Load(elsewhere.File("tiny-room.png")).Width, PngImage.Load(elsewhere.File("tiny-room.png")).Height));
        dir.AssertOnly(["tiny-room.json"]);
    }
}
