using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Animation;

/// <summary>
/// <c>render --frames</c> of an animated scene: frame N is the still render of the scene holding the tracks' values at
/// N (computed here from the closed forms, on keys chosen so every value is exact in binary), byte for byte; outputs are
/// named by the documented pattern; bad keyframes are reported at their file:line:column.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class AnimatedSceneTests
{
    // Every track spans frames 0..8 (step: 0..4), so at frame 2 u = 1/4 and at frame 6 u = 3/4.
    private const string Animation = """
        ,
          "animation": {
            "frames": [0, 8],
            "fps": 12,
            "tracks": [
              { "target": "camera.position", "keys": [ { "frame": 0, "value": [0, 1, 4] }, { "frame": 8, "value": [1, 1.5, 6] } ] },
              { "target": "camera.fovY", "interpolation": "smooth", "keys": [ { "frame": 0, "value": 40 }, { "frame": 8, "value": 56 } ] },
              { "target": "fields[lens].transform.position", "keys": [ { "frame": 0, "value": [0, 1, 0] }, { "frame": 8, "value": [0.5, 1, 0] } ] },
              { "target": "fields[0].rOuter", "keys": [ { "frame": 0, "value": 0.75 }, { "frame": 8, "value": 0.875 } ] },
              { "target": "objects[ball].center", "interpolation": "step", "keys": [ { "frame": 0, "value": [0, 1, -2] }, { "frame": 4, "value": [0.25, 1, -2] } ] },
              { "target": "background.color", "keys": [ { "frame": 0, "value": [0, 0.25, 0.5] }, { "frame": 8, "value": [0.5, 0.25, 1] } ] }
            ]
          }
        }
        """;

    private static string Animated(string animation = Animation)
    {
        string text = SmallScene.Text.TrimEnd();
        return text[..^1].TrimEnd() + animation;
    }

    /// <summary>The small scene with the values of frame 2 or 6 written in by hand (closed forms, exact).</summary>
    private static string Still(int frame)
    {
        double u = frame / 8.0, s = u * u * (3 - 2 * u);   // linear and smooth parameters: 1/4 → s = 5/32, 3/4 → s = 27/32
        string V(params double[] v) => "[" + string.Join(", ", v.Select(x => x.ToString("R", System.Globalization.CultureInfo.InvariantCulture))) + "]";
        string text = SmallScene.Text
            .Replace("\"position\": [0, 1, 4]", "\"position\": " + V(u, 1 + 0.5 * u, 4 + 2 * u))
            .Replace("\"fovY\": 45", "\"fovY\": " + (40 + 16 * s).ToString("R", System.Globalization.CultureInfo.InvariantCulture))
            .Replace("\"transform\": { \"position\": [0, 1, 0] }", "\"transform\": { \"position\": " + V(0.5 * u, 1, 0) + " }")
            .Replace("\"rOuter\": 0.8", "\"rOuter\": " + (0.75 + 0.125 * u).ToString("R", System.Globalization.CultureInfo.InvariantCulture))
            .Replace("\"center\": [0, 1, -2]", "\"center\": " + (frame >= 4 ? V(0.25, 1, -2) : V(0, 1, -2)))
            .Replace("\"color\": [0.1, 0.1, 0.1]", "\"color\": " + V(0.5 * u, 0.25, 0.5 + 0.5 * u));
        Assert.DoesNotContain("\"fovY\": 45", text); // every replacement found its key
        Assert.DoesNotContain("0.1, 0.1, 0.1", text);
        return text;
    }

    /// <summary>PNG chunks other than text: the image itself (text records the scene file, frame and command line).</summary>
    private static List<string> ImageChunks(string path) =>
        PngTestChunks.Parse(File.ReadAllBytes(path)).Where(c => c.Type is not ("tEXt" or "iTXt")).Select(c => c.Type + Convert.ToHexString(c.Data)).ToList();

    [Theory]
    [InlineData(2)]
    [InlineData(6)]
    public void FrameEqualsTheStillSceneWithTheInterpolatedValues(int frame)
    {
        using var dir = new OutputFolder();
        string animated = dir.WriteScene("animated.json", Animated());
        string still = dir.WriteScene("still.json", Still(frame));
        CliResult a = CliRunner.Run("render", animated, "--frames", $"{frame}..{frame}", "-o", dir.File("shot.png"), "--linear", dir.File("shot.pfm"),
            "--aov", "steps=" + dir.File("steps.npy"), "-q");
        Assert.True(a.ExitCode == 0, a.ToString());
        CliResult s = CliRunner.Run("render", still, "-o", dir.File("still.png"), "--linear", dir.File("still.pfm"), "--aov", "steps=" + dir.File("still-steps.npy"), "-q");
        Assert.True(s.ExitCode == 0, s.ToString());

        string n = $"{frame:D4}";
        Assert.Equal(File.ReadAllBytes(dir.File("still.pfm")), File.ReadAllBytes(dir.File($"shot.{n}.pfm")));
        Assert.Equal(File.ReadAllBytes(dir.File("still-steps.npy")), File.ReadAllBytes(dir.File($"steps.{n}.npy")));
        Assert.Equal(ImageChunks(dir.File("still.png")), ImageChunks(dir.File($"shot.{n}.png")));
        Assert.Equal($"{frame}", PngText.Read(dir.File($"shot.{n}.png"))["xprimeray.frame"]);
    }

    [Fact]
    public void ConsecutiveFramesDifferAndAreNamedByThePattern()
    {
        using var dir = new OutputFolder();
        string animated = dir.WriteScene("animated.json", Animated());
        CliResult r = CliRunner.Run("render", animated, "--frames", "1..3", "-o", dir.File("s.###.png"), "--linear", dir.File("lin.pfm"));
        Assert.True(r.ExitCode == 0, r.ToString());
        dir.AssertOnly(["animated.json", "s.001.png", "s.002.png", "s.003.png", "lin.0001.pfm", "lin.0002.pfm", "lin.0003.pfm"]);
        Assert.NotEqual(File.ReadAllBytes(dir.File("lin.0001.pfm")), File.ReadAllBytes(dir.File("lin.0002.pfm")));
        // Progress across the sequence: one line per frame with its place in the whole.
        Assert.Contains("frame 1 (1/3, 33 %): wrote " + dir.File("s.001.png"), r.StdErr);
        Assert.Contains("frame 3 (3/3, 100 %): wrote ", r.StdErr);
    }

    /// <summary>1-based line and column of the first character of <paramref name="marker"/> (which occurs once) plus <paramref name="offset"/>.</summary>
    private static string At(string text, string marker, int offset = 0)
    {
        int i = text.IndexOf(marker, StringComparison.Ordinal);
        Assert.True(i >= 0 && text.IndexOf(marker, i + 1, StringComparison.Ordinal) < 0, $"'{marker}' must occur once");
        i += offset;
        int line = 1 + text[..i].Count(c => c == '\n'), column = i - (text.LastIndexOf('\n', i - 1) + 1) + 1;
        return $"{line}:{column}";
    }

    [Theory]
    // A value the scene cannot take, at the key it comes from (checked at every key before any frame renders).
    [InlineData("{ \"frame\": 8, \"value\": 56 }", "{ \"frame\": 8, \"value\": 200 }", "\"value\": 200", 9, "fovY must lie strictly between 0 and 180 degrees but is 200")]
    // A target that names no element: at the target, with the names there are.
    [InlineData("fields[lens].transform", "fields[lenz].transform", "\"fields[lenz]", 0, "'fields' has no element named lenz")]
    [InlineData("{ \"frame\": 4, \"value\": [0.25, 1, -2] }", "{ \"frame\": 0, \"value\": [0.25, 1, -2] }", "\"frame\": 0, \"value\": [0.25", 9, "keyframe frames must increase along the track, but frame 0 follows frame 0")]
    [InlineData("{ \"frame\": 8, \"value\": 0.875 }", "{ \"frame\": 8, \"vaule\": 0.875 }", "\"vaule\"", 0, "unknown key 'vaule' in a keyframe")]
    [InlineData("{ \"frame\": 8, \"value\": [1, 1.5, 6] }", "{ \"frame\": 8, \"value\": [1, 1.5] }", "[1, 1.5]", 0, "this key's value has 2 numbers but the track's first key has 3 numbers")]
    [InlineData("\"interpolation\": \"smooth\"", "\"interpolation\": \"smoth\"", "\"smoth\"", 0, "smoth")]
    // A key the scene does not have: at the target, once, as the scene reader names unknown keys.
    [InlineData("\"target\": \"camera.fovY\"", "\"target\": \"camera.fov\"", "\"camera.fov\"", 0, "unknown key 'fov' in the camera")]
    public void BadKeyframesAreReportedAtFileLineColumn(string find, string replace, string marker, int offset, string message)
    {
        using var dir = new OutputFolder();
        string text = Animated(Animation.Replace(find, replace));
        Assert.NotEqual(Animated(), text);
        string scene = dir.WriteScene("animated.json", text);
        CliResult r = CliRunner.Run("render", scene, "--frames", "0..8", "-o", dir.File("s.png"), "-q");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains($"{scene}:{At(text, marker, offset)}: error: ", r.StdErr);
        Assert.Contains(message, r.StdErr);
        dir.AssertOnly(["animated.json"]);
    }

    [Fact]
    public void FramesOnAStillSceneOrOutsideTheShotAndMovieWithoutFramesAreRefused()
    {
        using var dir = new OutputFolder();
        string still = dir.WriteScene("still.json", SmallScene.Text);
        string animated = dir.WriteScene("animated.json", Animated());
        CliResult r = CliRunner.Run("render", still, "--frames", "1..2", "-o", dir.File("s.png"));
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("has no \"animation\"", r.StdErr);
        r = CliRunner.Run("render", animated, "--frames", "5..9", "-o", dir.File("s.png"));
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--frames 5..9 reaches outside the scene's frames 0..8", r.StdErr);
        r = CliRunner.Run("render", animated, "-o", dir.File("s.png"), "--movie", dir.File("m.mp4"));
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--movie assembles the frames of --frames A..B", r.StdErr);
        r = CliRunner.Run("render", animated, "--frames", "1..2", "-o", "-");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--frames writes one PNG per frame", r.StdErr);
        dir.AssertOnly(["animated.json", "still.json"]);
    }

    [Fact]
    public void MovieWithoutFfmpegSaysHowToGetIt()
    {
        using var dir = new OutputFolder();
        string animated = dir.WriteScene("animated.json", Animated());
        string? path = Environment.GetEnvironmentVariable("PATH");
        try
        {
            Environment.SetEnvironmentVariable("PATH", dir.Path);   // a folder without ffmpeg (this collection runs alone)
            CliResult r = CliRunner.Run("render", animated, "--frames", "0..1", "-o", dir.File("s.png"), "--movie", dir.File("m.mp4"));
            Assert.Equal(2, r.ExitCode);
            Assert.Contains("--movie assembles the frames with ffmpeg, which is not installed (on Debian: apt-get install ffmpeg)", r.StdErr);
        }
        finally { Environment.SetEnvironmentVariable("PATH", path); }
        dir.AssertOnly(["animated.json"]);   // refused before any frame is rendered
    }

    [SkippableFact]
    public void MovieHoldsEveryFrameAtTheScenesRate()
    {
        string ffprobe = ExternalTool.Require("ffprobe", "ffmpeg");
        ExternalTool.Require("ffmpeg", "ffmpeg");
        using var dir = new OutputFolder();
        string animated = dir.WriteScene("animated.json", Animated());
        CliResult r = CliRunner.Run("render", animated, "--frames", "2..5", "-o", dir.File("s.png"), "--movie", dir.File("m.mp4"));
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.Contains("wrote " + dir.File("m.mp4") + " (4 frames at 12 fps)", r.StdErr);
        ToolResult probe = ExternalTool.Run(ffprobe, "-v", "error", "-count_frames", "-show_entries", "stream=codec_name,width,height,nb_read_frames,r_frame_rate", "-of", "default=nw=1", dir.File("m.mp4"));
        Assert.True(probe.ExitCode == 0, probe.ToString());
        // The 16×9 film is padded to even sides for H.264's 4:2:0 chroma.
        Assert.Equal("codec_name=h264\nwidth=16\nheight=10\nr_frame_rate=12/1\nnb_read_frames=4", probe.StdOut.Trim());
    }
}
