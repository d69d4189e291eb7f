using System.IO;
using XPrimeRay.SceneHost.Tests.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// Bad input end to end: one clear message on stderr, a non-zero exit code (2 bad input, 3 output error), and no
/// output file created or overwritten — every output is pre-created with known bytes or must stay absent.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliBadInputTests
{
    private const int BadInput = 2;
    private const int OutputError = 3;

    /// <summary>
    /// One edit to the small scene; '§' marks where the error must point (line:column counted by plain string scanning).
    /// </summary>
    [Theory]
    [InlineData("malformed JSON", "\"fovY\": 45,\n    \"resolution\"", "\"fovY\": 45\n    §\"resolution\"", "malformed JSON", "missing comma")]
    [InlineData("unknown key", "\"rOuter\": 0.8", "§\"rOutr\": 0.8", "$.fields[0].rOutr", "did you mean 'rOuter'?")]
    [InlineData("wrong type", "\"fovY\": 45", "\"fovY\": §\"wide\"", "$.camera.fovY", "expected a number but found the string \"wide\"")]
    [InlineData("negative radius", "\"radius\": 0.5", "\"radius\": §-0.5", "$.objects[0].radius", "radius must be greater than 0 but is -0.5")]
    [InlineData("rInner = rOuter", "\"rInner\": 0,", "\"rInner\": §0.8,", "$.fields[0].rInner", "rInner (0.8) must be smaller than rOuter (0.8)")]
    [InlineData("rInner > rOuter", "\"rInner\": 0,", "\"rInner\": §1.5,", "$.fields[0].rInner", "rInner (1.5) must be smaller than rOuter (0.8)")]
    [InlineData("NaN literal", "\"fovY\": 45", "\"fovY\": §NaN", "malformed JSON", "JSON has no NaN or Infinity")]
    [InlineData("overflowing number", "\"fovY\": 45", "\"fovY\": §1e999", "$.camera.fovY", "not finite")]
    [InlineData("zero resolution", "[16, 9]", "[16, §0]", "$.camera.resolution[1]", "resolution height must be between 1 and 16384 but is 0")]
    [InlineData("fovY 0", "\"fovY\": 45", "\"fovY\": §0", "$.camera.fovY", "strictly between 0 and 180")]
    [InlineData("fovY 180", "\"fovY\": 45", "\"fovY\": §180", "$.camera.fovY", "strictly between 0 and 180")]
    [InlineData("formula syntax", "\"profile\": \"Luneburg\"", "\"curve\": \"Expression\", \"n\": §\"1 + * r\"", "$.fields[0].n", "unexpected '*' at column 5")]
    [InlineData("formula variable", "\"profile\": \"Luneburg\"", "\"curve\": \"Expression\", \"n\": §\"1 + 0.5*q\"", "$.fields[0].n", "unknown variable 'q'")]
    public void SceneErrorNamesFileLineColumnAndWritesNothing(string what, string find, string replaceMarked, string expect1, string expect2)
    {
        using var dir = new OutputFolder();
        (string text, int line, int column) = SceneFileTestSupport.Unmark(SmallScene.With(find, replaceMarked));
        string scene = dir.WriteScene("scene.json", text);
        dir.Precreate("out.png");

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--stats", dir.File("stats.json"),
            "--aov", "steps=" + dir.File("steps.npy"), "--linear", dir.File("linear.pfm"), "-q");

        Assert.True(r.ExitCode == BadInput, $"{what}: {r}");
        Assert.Contains($"{scene}:{line}:{column}: error: ", r.StdErr);
        Assert.Contains(expect1, r.StdErr);
        Assert.Contains(expect2, r.StdErr);
        Assert.Equal("", r.StdOut);
        dir.AssertOnly(["scene.json", "out.png"], "out.png");
    }

    [Fact]
    public void MissingEquirectImageNamesTheResolvedPath()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.With("\"type\": \"solid\", \"color\": [0.1, 0.1, 0.1]",
            "\"type\": \"equirect\", \"file\": \"maps/sky.hdr\""));

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        // Relative image paths resolve against the scene's folder, not the current one: the message must say where it looked.
        Assert.Contains($"'{Path.Combine(dir.Path, "maps", "sky.hdr")}' does not exist", r.StdErr);
        Assert.Contains("$.background.file", r.StdErr);
        dir.AssertOnly(["scene.json"]);
    }

    [Theory]
    [InlineData("--width", "0")]
    [InlineData("--height", "0")]
    [InlineData("--width", "16385")]
    [InlineData("--spp", "0")]
    [InlineData("--threads", "0")]
    public void OutOfRangeOverrideIsRejectedAndOverwritesNothing(string option, string value)
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        dir.Precreate("out.png");
        dir.Precreate("stats.json");

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--stats", dir.File("stats.json"), option, value, "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains(option, r.StdErr);
        Assert.Contains($"(got {value})", r.StdErr);
        dir.AssertOnly(["scene.json", "out.png", "stats.json"], "out.png", "stats.json");
    }

    [Theory]
    [InlineData("render")]
    [InlineData("trace")]
    [InlineData("probe")]
    public void MissingSceneFileIsNamed(string command)
    {
        using var dir = new OutputFolder();
        string missing = dir.File("no-such-scene.json");
        string[] args = command switch
        {
            "render" => ["render", missing, "-o", dir.File("out.png"), "-q"],
            "trace" => ["trace", missing, "--from", "0,0,0", "--dir", "0,0,-1"],
            _ => ["probe", missing, "--at", "0,0,0"],
        };

        CliResult r = CliRunner.Run(args);

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains($"'{missing}' does not exist", r.StdErr);
        dir.AssertOnly([]);
    }

    [Fact]
    public void RelativeMissingSceneNamesWhereItWasLookedFor()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.RunIn(dir.Path, "render", "scenes/missing.json", "-q");
        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains($"scene file 'scenes/missing.json' does not exist (looked for '{Path.Combine(dir.Path, "scenes", "missing.json")}')", r.StdErr);
        dir.AssertOnly([]);
    }

    [Fact]
    public void FolderGivenAsSceneIsCalledAFolder()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run("probe", dir.Path, "--at", "0,0,0");
        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains("is a folder, not a scene file", r.StdErr);
    }

    [Fact]
    public void OutputInMissingDirectoryFailsBeforeAnyOtherOutputIsWritten()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        string target = Path.Combine(dir.Path, "no-such-dir", "steps.npy");

        // The bad path is the last output: the good ones before it must not have been written either.
        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--stats", dir.File("stats.json"),
            "--aov", "steps=" + target, "-q");

        Assert.True(r.ExitCode == OutputError, r.ToString());
        Assert.Contains($"directory '{Path.GetDirectoryName(target)}' does not exist", r.StdErr);
        dir.AssertOnly(["scene.json"]);
    }

    [Fact]
    public void OutputUnderARegularFileNamesThatFile()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        string blocker = dir.Precreate("notes.txt");

        CliResult r = CliRunner.Run("render", scene, "-o", Path.Combine(blocker, "sub", "out.png"), "-q");

        Assert.True(r.ExitCode == OutputError, r.ToString());
        Assert.Contains($"'{blocker}' is a file, not a directory", r.StdErr);
        dir.AssertOnly(["scene.json", "notes.txt"], "notes.txt");
    }

    [Fact]
    public void OutputPathThatIsADirectoryIsRejected()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        Directory.CreateDirectory(dir.File("out.png"));

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "-q");

        Assert.True(r.ExitCode == OutputError, r.ToString());
        Assert.Contains("is a directory", r.StdErr);
        Assert.Empty(Directory.GetFileSystemEntries(dir.File("out.png")));
    }

    [Theory]
    [InlineData("")]
    [InlineData("=x.npy")]
    [InlineData("steps=")]
    public void MalformedAovSpecIsRejected(string spec)
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        dir.Precreate("out.png");

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--aov", spec, "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains($"--aov '{spec}' must look like NAME=FILE.npy", r.StdErr);
        dir.AssertOnly(["scene.json", "out.png"], "out.png");
    }

    [Fact]
    public void UnknownAovNameListsTheKnownOnes()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        dir.Precreate("out.png");

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--aov", "depth=" + dir.File("depth.npy"), "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains("unknown AOV 'depth'", r.StdErr);
        Assert.Contains("termination, path_length, normal, instance_id, steps", r.StdErr);
        dir.AssertOnly(["scene.json", "out.png"], "out.png");
    }

    [Fact]
    public void LinearImageWithUnknownExtensionIsRejected()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--linear", dir.File("out.tiff"), "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains("must end in .pfm, .hdr, .exr or .fits", r.StdErr);
        dir.AssertOnly(["scene.json"]);
    }

    [Fact]
    public void TwoOutputsOnOnePathAreRejected()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        dir.Precreate("out.png");

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--stats", dir.File("out.png"), "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains("two outputs would both be written", r.StdErr);
        dir.AssertOnly(["scene.json", "out.png"], "out.png");
    }

    [Theory]
    [InlineData("--from", "1,2")]
    [InlineData("--from", "1,2,x")]
    [InlineData("--from", "1,2,3,4")]
    [InlineData("--from", "nan,0,0")]
    [InlineData("--dir", "0,0,1e999")]
    public void BadTraceVectorIsAParseErrorWithExitCodeTwo(string option, string value)
    {
        string scene = BundledScenes.Scene("luneburg");
        string[] args = option == "--from"
            ? ["trace", scene, "--from", value, "--dir", "0,0,-1", "--json"]
            : ["trace", scene, "--from", "0,1,4", "--dir", value, "--json"];

        CliResult r = CliRunner.Run(args);

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains($"'{value}' is not a vector", r.StdErr);
        // The error alone, not buried under the help page, and nothing on stdout that a JSON consumer would choke on.
        Assert.DoesNotContain("Usage:", r.StdOut + r.StdErr);
        Assert.Equal("", r.StdOut.Trim());
    }

    [Fact]
    public void ZeroProbeDirectionIsRejected()
    {
        // A zero --dir used to be taken silently as "no direction" (acceleration ∇n/n).
        CliResult r = CliRunner.Run("probe", BundledScenes.Scene("luneburg"), "--at", "0.3,1.1,0.8", "--dir", "0,0,0", "--json");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains("--dir must be a non-zero vector", r.StdErr);
        Assert.Equal("", r.StdOut);
    }

    [Fact]
    public void ZeroTraceDirectionIsRejected()
    {
        CliResult r = CliRunner.Run("trace", BundledScenes.Scene("luneburg"), "--from", "0,1,4", "--dir", "0,0,0");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains("--dir must be a non-zero vector", r.StdErr);
    }

    [Theory]
    [InlineData("--width", "wide", "--width: 'wide' is not a whole number.")]
    [InlineData("--spp", "1.5", "--spp: '1.5' is not a whole number.")]
    [InlineData("--seed", "-1", "--seed: '-1' is not a seed")]
    [InlineData("--tonemap", "filmic", "--tonemap: 'filmic' is not one of Clamp, Reinhard, AcesFitted.")]
    [InlineData("--threads", "all", "--threads: 'all' is not a whole number.")]
    public void UnparsableOptionValueSaysWhatToWriteAndExitsTwo(string option, string value, string message)
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), option, value, "-q");

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.Contains(message, r.StdErr);
        Assert.DoesNotContain("System.", r.StdErr); // no .NET type names
        Assert.Contains("Run 'xprimeray render --help' for usage.", r.StdErr);
        dir.AssertOnly(["scene.json"]);
    }

    [Fact]
    public void ChoiceOptionsIgnoreCase()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--tonemap", "reinhard", "-q");
        Assert.True(r.ExitCode == 0, r.ToString());
    }
}
