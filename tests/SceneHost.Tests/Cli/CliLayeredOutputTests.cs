using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Security.Cryptography;
using System.Text;
using System.Text.RegularExpressions;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// <c>render --linear FILE.exr|FILE.fits</c> with AOVs, and the provenance every format that can carry text records:
/// read back with exrheader (openexr), astropy (python3-astropy) and our PNG chunk parser. The configuration text is
/// checked against its hash with SHA-256 computed here, so a header whose text and hash disagree fails.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliLayeredOutputTests
{
    private static CliResult Render(OutputFolder dir, params string[] extra)
    {
        string[] args = ["render", BundledScenes.Scene("luneburg"), "-o", dir.File("out.png"), "--width", "20", "--height", "12", "-q", .. extra];
        CliResult r = CliRunner.Run(args);
        Assert.True(r.ExitCode == 0, r.ToString());
        return r;
    }

    private static string HashOf(string configText) => Convert.ToHexString(SHA256.HashData(Encoding.UTF8.GetBytes(configText)))[..16].ToLowerInvariant();

    [Fact]
    public void PngRecordsCommandLineAndAConfigTextMatchingItsHash()
    {
        using var dir = new OutputFolder();
        Render(dir, "--seed", "3", "--stats", dir.File("s.json"));
        Dictionary<string, string> text = PngText.Read(dir.File("out.png"));
        string command = $"xprimeray render {BundledScenes.Scene("luneburg")} -o {dir.File("out.png")} --width 20 --height 12 -q --seed 3 --stats {dir.File("s.json")}";
        Assert.Equal(command, text["xprimeray.command_line"]);
        using (var stats = System.Text.Json.JsonDocument.Parse(File.ReadAllBytes(dir.File("s.json"))))
        {
            Assert.Equal(command, stats.RootElement.GetProperty("command_line").GetString());
            Assert.Equal(text["xprimeray.config_hash"], stats.RootElement.GetProperty("config_hash").GetString());
            Assert.Equal(text["Software"], stats.RootElement.GetProperty("software").GetString());
        }
        Assert.Equal(HashOf(text["xprimeray.config"]), text["xprimeray.config_hash"]);
        Assert.Contains("film.seed=3\n", text["xprimeray.config"]);
    }

    [SkippableTheory]
    [InlineData("half", "16-bit floating-point")]
    [InlineData("float", "32-bit floating-point")]
    public void ExrHoldsRadianceAovChannelsAndProvenance(string precision, string typeText)
    {
        string exrheader = ExternalTool.Require("exrheader", "openexr");
        using var dir = new OutputFolder();
        Render(dir, "--linear", dir.File("out.exr"), "--exr-precision", precision, "--aov", "normal", "--aov", "steps=" + dir.File("steps.npy"));
        dir.AssertOnly(["out.exr", "out.png", "steps.npy"]);

        ToolResult r = ExternalTool.Run(exrheader, dir.File("out.exr"));
        Assert.True(r.ExitCode == 0, r.ToString());
        string[] channels = Regex.Matches(r.StdOut, @"^\s{4}(\S+), (.+?), sampling 1 1$", RegexOptions.Multiline).Select(m => m.Groups[1].Value + ":" + m.Groups[2].Value).ToArray();
        Assert.Equal(new[] { $"B:{typeText}", $"G:{typeText}", $"R:{typeText}", "normal.X:32-bit floating-point", "normal.Y:32-bit floating-point",
            "normal.Z:32-bit floating-point", "steps:32-bit unsigned integer" }, channels);
        string Attribute(string name) => Regex.Match(r.StdOut, "^" + Regex.Escape(name) + @" \(type string\): ""(.*?)""$", RegexOptions.Multiline | RegexOptions.Singleline).Groups[1].Value;
        Assert.Contains("--exr-precision " + precision, Attribute("xprimeray.command_line"));
        Assert.Equal(HashOf(Attribute("xprimeray.config")), Attribute("xprimeray.config_hash"));
        Assert.Equal("luneburg", Attribute("xprimeray.scene"));
    }

    [Fact]
    public void ExrChannelsHoldTheFilmAndTheAovsBitForBit()
    {
        // Read back with the test's own EXR reader (written from the file layout, no writer code) and compared with the
        // PFM (float radiance) and the .npy files of the same render: same bits, channel by channel.
        using var dir = new OutputFolder();
        Render(dir, "--linear", dir.File("out.exr"), "--exr-precision", "float", "--aov", "normal=" + dir.File("n.npy"), "--aov", "steps=" + dir.File("s.npy"),
            "--aov", "termination=" + dir.File("t.npy"));
        ExrTestReader.Image exr = ExrTestReader.Read(File.ReadAllBytes(dir.File("out.exr")));
        Render(dir, "--linear", dir.File("out.pfm"));
        const int W = 20, H = 12;
        Assert.Equal((W, H), (exr.Width, exr.Height));

        byte[] pfm = File.ReadAllBytes(dir.File("out.pfm"));
        int data = pfm.Length - 12 * W * H;   // PFM: float32 RGB after the header, bottom row first
        for (int y = 0; y < H; y++)
            for (int x = 0; x < W; x++)
                for (int c = 0; c < 3; c++)
                    Assert.Equal(BitConverter.ToUInt32(pfm, data + 4 * (3 * ((H - 1 - y) * W + x) + c)), exr.Bits["RGB"[c].ToString()][y * W + x]);

        uint[] Npy(string file, out string descr)
        {
            byte[] b = File.ReadAllBytes(dir.File(file));
            var head = NpyHeader.Parse(b);
            descr = head.Descr;
            int size = descr.EndsWith('1') ? 1 : 4;
            return Enumerable.Range(0, (int)head.ElementCount).Select(i => size == 1 ? b[head.DataOffset + i] : BitConverter.ToUInt32(b, head.DataOffset + 4 * i)).ToArray();
        }
        uint[] normal = Npy("n.npy", out _);
        for (int c = 0; c < 3; c++)
            Assert.Equal(Enumerable.Range(0, W * H).Select(p => normal[3 * p + c]), exr.Bits["normal." + "XYZ"[c]]);
        Assert.Equal(2, exr.Types["normal.X"]);   // FLOAT
        Assert.Equal(0, exr.Types["steps"]);      // UINT, as the counts are
        Assert.Equal(0, exr.Types["termination"]);
        Assert.Equal(Npy("s.npy", out _), exr.Bits["steps"]);
        Assert.Equal(Npy("t.npy", out _), exr.Bits["termination"]);
        Assert.Contains(exr.Bits["termination"], v => v != 0);   // the lens scene has hits and escapes: not an all-zero AOV
        Assert.Contains(exr.Bits["termination"], v => v == 0);
    }

    private const string FitsScript = """
        import sys, hashlib, codecs
        from astropy.io import fits
        hdul = fits.open(sys.argv[1])
        hdul.verify('exception')
        hd = hdul[0].header
        text = codecs.decode(hd['XPRIMERAY.CONFIG'], 'unicode_escape')
        assert hashlib.sha256(text.encode()).hexdigest()[:16] == hd['XPRIMERAY.CONFIG_HASH'], 'hash of the config text'
        assert hd['XPRIMERAY.CONFIG.FILM.WIDTH'] == '20' and hd['XPRIMERAY.CONFIG.FILM.SPP'] == '2'
        assert 'film.spp=2\n' in text
        assert hdul[0].data.shape == (3, 12, 20)
        assert [x.name for x in hdul[1:]] == ['normal', 'termination'], [x.name for x in hdul]
        assert hdul['normal'].data.shape == (3, 12, 20) and hdul['termination'].data.shape == (12, 20)
        print(hd['XPRIMERAY.COMMAND_LINE'])
        """;

    [SkippableFact]
    public void FitsHoldsRadianceAovExtensionsConfigurationAndHash()
    {
        string python = ExternalTool.RequireAstropy();
        using var dir = new OutputFolder();
        Render(dir, "--spp", "2", "--linear", dir.File("out.fits"), "--aov", "termination", "--aov", "normal");
        dir.AssertOnly(["out.fits", "out.png"]);
        File.WriteAllText(dir.File("check.py"), FitsScript);
        ToolResult r = ExternalTool.Run(python, dir.File("check.py"), dir.File("out.fits"));
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.EndsWith("--aov termination --aov normal", r.StdOut.Trim());
    }

    [Fact]
    public void AnAovWithoutAFileNeedsAnExrOrFitsLinearImage()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run("render", BundledScenes.Scene("luneburg"), "-o", dir.File("out.png"), "--linear", dir.File("out.pfm"), "--aov", "normal");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--aov normal without a file stores the AOV inside the linear image, which must then be an .exr or .fits", r.StdErr);
        r = CliRunner.Run("render", BundledScenes.Scene("luneburg"), "-o", dir.File("out.png"), "--linear", dir.File("out.exr"), "--exr-precision", "double");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--exr-precision 'double' must be half or float.", r.StdErr);
        r = CliRunner.Run("render", BundledScenes.Scene("luneburg"), "-o", dir.File("out.png"), "--linear", dir.File("out.fits"), "--exr-precision", "float");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--exr-precision sets the precision of an .exr --linear image, and there is none here", r.StdErr);
        r = CliRunner.Run("render", BundledScenes.Scene("luneburg"), "-o", dir.File("out.png"), "--linear", dir.File("out.exr"), "--aov", "steps", "--aov", "steps=" + dir.File("s.npy"));
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("--aov steps is given twice", r.StdErr);
        dir.AssertOnly([]);
    }
}
