using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

/// <summary>
/// <see cref="ExrWriter"/> checked with readers that share none of its code: OpenEXR's own exrheader (header, channel
/// list, attributes) and exrmaketiled (decompresses every channel of every block, failing on a malformed one), and
/// ffmpeg's EXR decoder for the R, G, B values.
/// </summary>
public class ExrWriterTests
{
    // 37 columns (odd, so the byte split of ZIP's predictor has an unpaired byte) and 19 rows: one full 16-line block
    // and one short block.
    private const int W = 37, H = 19;

    private static float[] Rgb()
    {
        float[] rgb = new float[3 * W * H];
        for (int p = 0; p < W * H; p++)
        {
            rgb[3 * p] = 0.001f + p * 0.37f;                         // 0.001 … 260: many binades
            rgb[3 * p + 1] = MathF.Sin(p * 0.21f) * 3f;              // signed
            rgb[3 * p + 2] = p % 7 == 0 ? 0f : 1f / (1 + p % 13);    // zeros and fractions
        }
        return rgb;
    }

    private static string WriteFile(TempDirectory dir, SampleType rgbType, out float[] rgb, out float[] depth)
    {
        rgb = Rgb();
        depth = Enumerable.Range(0, W * H).Select(p => 1e6f + p).ToArray();   // beyond half's range: only float holds it
        int[] counts = Enumerable.Range(0, W * H).Select(p => p * 1000).ToArray();
        var channels = new List<ImageChannel>
        {
            new("R", rgbType, rgb, 3, 0), new("G", rgbType, rgb, 3, 1), new("B", rgbType, rgb, 3, 2),
            new("Depth", SampleType.Float, depth),   // sorts between B and G: the pixel rows interleave it with them
            new("steps", SampleType.UInt, counts),
        };
        string path = dir.File("image.exr");
        using (var f = File.Create(path))
            ExrWriter.Write(f, W, H, channels, [new("xprimeray.config_hash", "0123456789abcdef"), new("multi", "line one\nline two")]);
        return path;
    }

    [SkippableTheory]
    [InlineData(SampleType.Half, "16-bit floating-point")]
    [InlineData(SampleType.Float, "32-bit floating-point")]
    public void ExrheaderListsChannelsAttributesAndWindow(SampleType type, string typeText)
    {
        string exrheader = ExternalTool.Require("exrheader", "openexr");
        using var dir = new TempDirectory();
        string path = WriteFile(dir, type, out _, out _);

        ToolResult r = ExternalTool.Run(exrheader, path);
        Assert.True(r.ExitCode == 0, r.ToString());
        string[] channels = Regex.Matches(r.StdOut, @"^\s{4}(\S+), (.+?), sampling 1 1$", RegexOptions.Multiline)
            .Select(m => m.Groups[1].Value + ":" + m.Groups[2].Value).ToArray();
        Assert.Equal(new[] { $"B:{typeText}", "Depth:32-bit floating-point", $"G:{typeText}", $"R:{typeText}", "steps:32-bit unsigned integer" }, channels);
        Assert.Contains("compression (type compression): zip, multi-scanline blocks", r.StdOut);
        Assert.Contains($"dataWindow (type box2i): (0 0) - ({W - 1} {H - 1})", r.StdOut);
        Assert.Contains("xprimeray.config_hash (type string): \"0123456789abcdef\"", r.StdOut);
        Assert.Contains("multi (type string): \"line one\nline two\"", r.StdOut);
    }

    [SkippableTheory]
    [InlineData(SampleType.Half)]
    [InlineData(SampleType.Float)]
    public void ExrmaketiledDecodesEveryChannel(SampleType type)
    {
        string tiler = ExternalTool.Require("exrmaketiled", "openexr");
        using var dir = new TempDirectory();
        string path = WriteFile(dir, type, out _, out _);
        ToolResult r = ExternalTool.Run(tiler, path, dir.File("tiled.exr"));
        Assert.True(r.ExitCode == 0 && File.Exists(dir.File("tiled.exr")), r.ToString());
    }

    [SkippableTheory]
    [InlineData(SampleType.Half)]
    [InlineData(SampleType.Float)]
    public void FfmpegDecodesTheRadiance(SampleType type)
    {
        string ffmpeg = ExternalTool.Require("ffmpeg", "ffmpeg");
        using var dir = new TempDirectory();
        string path = WriteFile(dir, type, out float[] rgb, out _);
        string raw = dir.File("image.raw");
        ToolResult r = ExternalTool.Run(ffmpeg, "-v", "error", "-y", "-i", path, "-f", "rawvideo", "-pix_fmt", "gbrpf32le", raw);
        Assert.True(r.ExitCode == 0, r.ToString());

        byte[] bytes = File.ReadAllBytes(raw);
        Assert.Equal(3 * 4 * W * H, bytes.Length);
        float[] planes = new float[bytes.Length / 4];
        Buffer.BlockCopy(bytes, 0, planes, 0, bytes.Length);
        int worst = -1;
        double worstError = 0;
        for (int p = 0; p < W * H; p++)
            for (int c = 0; c < 3; c++)
            {
                int plane = c switch { 0 => 2, 1 => 0, _ => 1 };   // gbrp: G, B, R planes; top row first, as EXR's increasing y
                float got = planes[plane * W * H + p], want = rgb[3 * p + c];
                // Float is stored exactly. Half rounds to nearest: relative error at most 2^-11 for normal values, which all
                // nonzero test values are (|v| ≥ 0.001 > 2^-14); zeros stay exact.
                double error = Math.Abs(got - want), bound = type == SampleType.Float ? 0 : Math.Abs(want) * Math.Pow(2, -11);
                if (error > bound && error - bound > worstError) { worstError = error - bound; worst = 3 * p + c; }
            }
        Assert.True(worst < 0, $"sample {worst} is off by {worstError} beyond the rounding bound");
    }

    [Fact]
    public void RejectsDuplicateAndOverlongNamesAndShortChannels()
    {
        float[] data = new float[4];
        Assert.Throws<ArgumentException>(() => ExrWriter.Write(Stream.Null, 2, 2, [new("R", SampleType.Float, data), new("R", SampleType.Float, data)]));
        Assert.Throws<ArgumentException>(() => ExrWriter.Write(Stream.Null, 2, 2, [new(new string('x', 32), SampleType.Float, data)]));
        Assert.Throws<ArgumentException>(() => ExrWriter.Write(Stream.Null, 2, 3, [new("R", SampleType.Float, data)]));
        Assert.Throws<ArgumentException>(() => ExrWriter.Write(Stream.Null, 2, 2, [new("n", SampleType.UInt, new[] { 0f, 1.5f, 2f, 3f })]));
    }
}
