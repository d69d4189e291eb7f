using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text.Json;
using XPrimeRay.SceneHost.Farm;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Farm;

/// <summary>
/// <c>sweep</c>: the expansion order, the index (checked against each image's own PNG text), images equal to direct renders
/// of the same settings, the camera.inclination geometry, and the emitted Indexed Job run pod by pod.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class SweepTests
{
    private static readonly string[] Small = ["--width", "20", "--height", "14", "--spp", "1", "--threads", "2", "-q"];

    [Fact]
    public void EveryCombinationIsRenderedAndIndexedWithItsConfigHash()
    {
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        CliResult r = CliRunner.Run(["sweep", scene, "--vary", "metric.spin=0,0.9", "--vary", "camera.inclination=30,60,85", "--out", dir.File("sweep"), .. Small]);
        Assert.True(r.ExitCode == 0, r.ToString());

        string[] csv = File.ReadAllLines(Path.Combine(dir.Path, "sweep", "index.csv"));
        Assert.Equal("index,image,metric.spin,camera.inclination,config_hash,scene_sha256,scene", csv[0]);
        Assert.Equal(7, csv.Length);
        using var json = JsonDocument.Parse(File.ReadAllText(Path.Combine(dir.Path, "sweep", "index.json")));
        var points = json.RootElement.GetProperty("points").EnumerateArray().ToArray();
        string[] expectedOrder = ["0/30", "0/60", "0/85", "0.9/30", "0.9/60", "0.9/85"]; // first axis slowest
        for (int i = 0; i < 6; i++)
        {
            string[] row = csv[i + 1].Split(',');
            JsonElement p = points[i];
            Assert.Equal($"{row[2]}/{row[3]}", expectedOrder[i]);
            Assert.Equal(row[2], p.GetProperty("values").GetProperty("metric.spin").GetString());
            string png = Path.Combine(dir.Path, "sweep", row[1]);
            // The index's hash is the one the renderer stamped into that very image.
            Assert.Equal(row[4], PngText.Read(png)["xprimeray.config_hash"]);
            Assert.Equal(row[4], p.GetProperty("configHash").GetString());
        }
        Assert.Equal(6, csv.Skip(1).Select(l => l.Split(',')[4]).Distinct().Count());
    }

    [Fact]
    public void ARerunKeepsFinishedPointsAndRendersTheRest()
    {
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        string[] sweep = ["sweep", scene, "--vary", "metric.spin=0,0.5,0.9", "--out", dir.File("sweep"), "--width", "12", "--height", "8", "--spp", "1", "--threads", "2"];
        Assert.Equal(0, CliRunner.Run(sweep).ExitCode);
        string Png(int i) => Path.Combine(dir.Path, "sweep", $"kerr-disk-{i:D4}.png");
        // Point 0 as an interrupted render left it (fewer rows), point 1 deleted, point 2 untouched.
        byte[] untouched = File.ReadAllBytes(Png(2));
        // (An interrupted render writes its PNG with the rows it finished: the same text, "xprimeray.rows" short of all.)
        var text = PngTextReader.TryRead(Png(0))!.Select(kv => kv.Key == "xprimeray.rows" ? new KeyValuePair<string, string>(kv.Key, "3/8") : kv).ToList();
        File.WriteAllBytes(Png(0), PngEncoder.Encode(new byte[12 * 8 * 3], 12, 8, 3, text));
        File.Delete(Png(1));
        File.SetLastWriteTimeUtc(Png(2), new DateTime(2001, 1, 1, 0, 0, 0, DateTimeKind.Utc));

        CliResult again = CliRunner.Run(sweep);
        Assert.True(again.ExitCode == 0, again.ToString());
        Assert.Contains("point 3/3 (metric.spin=0.9): kept", again.StdErr);
        Assert.DoesNotContain("point 1/3 (metric.spin=0): kept", again.StdErr);
        Assert.DoesNotContain("point 2/3 (metric.spin=0.5): kept", again.StdErr);
        Assert.Equal("8/8", PngText.Read(Png(0))["xprimeray.rows"]);
        Assert.True(File.Exists(Png(1)));
        Assert.Equal(untouched, File.ReadAllBytes(Png(2)));
        Assert.Equal(new DateTime(2001, 1, 1, 0, 0, 0, DateTimeKind.Utc), File.GetLastWriteTimeUtc(Png(2)));

        // Another tone curve is another image, though the configuration hash is the same; --force renders everything.
        CliResult reinhard = CliRunner.Run([.. sweep, "--tonemap", "Reinhard"]);
        Assert.DoesNotContain(": kept", reinhard.StdErr);
        Assert.Equal("Reinhard", PngText.Read(Png(2))["xprimeray.tonemap"]);
        CliResult forced = CliRunner.Run([.. sweep, "--tonemap", "Reinhard", "--force"]);
        Assert.True(forced.ExitCode == 0, forced.ToString());
        Assert.DoesNotContain(": kept", forced.StdErr);
    }

    [Fact]
    public void APointsImageIsTheDirectRenderOfItsSettings()
    {
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("kerr-disk");
        CliResult r = CliRunner.Run(["sweep", scene, "--vary", "metric.spin=0.3,0.6", "--out", dir.File("sweep"), "--point", "1", .. Small]);
        Assert.True(r.ExitCode == 0, r.ToString());
        CliResult direct = CliRunner.Run(["render", scene, "-o", dir.File("direct.png"), "--set", "metric.spin=0.6", .. Small]);
        Assert.True(direct.ExitCode == 0, direct.ToString());
        // Same pixels and configuration; the provenance differs by design (each records its own command line).
        string swept = Path.Combine(dir.Path, "sweep", "kerr-disk-0001.png");
        Assert.Equal(PngImage.Load(dir.File("direct.png")).Rgb, PngImage.Load(swept).Rgb);
        Assert.Equal(PngText.Read(dir.File("direct.png"))["xprimeray.config_hash"], PngText.Read(swept)["xprimeray.config_hash"]);
        Assert.StartsWith("xprimeray sweep ", PngText.Read(swept)["xprimeray.command_line"]);
        Assert.False(File.Exists(Path.Combine(dir.Path, "sweep", "kerr-disk-0000.png")));
    }

    [Theory]
    [InlineData(30)]
    [InlineData(85)]
    [InlineData(150)]
    public void InclinationKeepsDistanceAndAzimuthAndSetsTheAngleFromUp(double degrees)
    {
        // kerr-disk: position (98.4808, 0, 17.3648) about the origin, up +z. Oracle: the angle between the new offset and up
        // is acos(z/|p|); the azimuth atan2(y, x) stays 0. Tolerance 1e-9 relative: a handful of double roundings.
        string text = SceneVariant.Derive(BundledScenes.Scene("kerr-disk"), [(SceneVariant.Inclination, degrees.ToString(CultureInfo.InvariantCulture))]);
        using var doc = JsonDocument.Parse(text, new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip });
        double[] p = doc.RootElement.GetProperty("camera").GetProperty("position").EnumerateArray().Select(v => v.GetDouble()).ToArray();
        double r = Math.Sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        double r0 = Math.Sqrt(98.4808 * 98.4808 + 17.3648 * 17.3648);
        Assert.Equal(r0, r, r0 * 1e-9);
        Assert.Equal(degrees, Math.Acos(p[2] / r) * 180 / Math.PI, 1e-9);
        Assert.Equal(0, Math.Atan2(p[1], p[0]), 1e-12);
    }

    [Fact]
    public void RelativeFileReferencesStayValidInTheCopy()
    {
        string text = SceneVariant.Derive(BundledScenes.Scene("mesh-lens"), [(SceneVariant.Inclination, "70")]);
        using var doc = JsonDocument.Parse(text, new JsonDocumentOptions { CommentHandling = JsonCommentHandling.Skip });
        string[] files = doc.RootElement.Descendants().Where(p => p.Name == "file").Select(p => p.Value.GetString()!).ToArray();
        Assert.NotEmpty(files);
        Assert.All(files, f => Assert.True(Path.IsPathRooted(f) && File.Exists(f), f));
    }

    [Theory]
    [InlineData(new[] { "--vary", "metric.spin=0,,1" }, "is empty")]
    [InlineData(new[] { "--vary", "metric.spin=0,1", "--vary", "metric.spin=0.5" }, "is given twice")]
    [InlineData(new[] { "--vary", "metric.spin=0,1", "--set", "metric.spin=0.5" }, "both set (--set) and varied")]
    [InlineData(new[] { "--vary", "camera.inclination=0,45" }, "strictly between 0 and 180")]
    [InlineData(new[] { "--vary", "film.bogus=1,2" }, "unknown key 'film.bogus'")]
    [InlineData(new[] { "--vary", "metric.spin=0,7" }, "sweep point 1 (metric.spin=7)")]
    [InlineData(new[] { "--vary", "metric.spin=0,1", "--image", "x" }, "--image applies only with --emit k8s")]
    public void BadSweepsAreRefusedBeforeAnyRender(string[] args, string message)
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run(["sweep", BundledScenes.Scene("kerr-disk"), "--out", dir.File("sweep"), .. Small, .. args]);
        Assert.Equal(2, r.ExitCode);
        Assert.Contains(message, r.StdErr);
        Assert.False(Directory.Exists(dir.File("sweep")) && Directory.GetFiles(dir.File("sweep"), "*.png").Length > 0);
    }

    [Fact]
    public void TheEmittedIndexedJobRendersEachPointInItsPod()
    {
        using var dir = new OutputFolder();
        string scene = dir.File("kerr-disk.json");
        File.Copy(BundledScenes.Scene("kerr-disk"), scene);
        CliResult r = CliRunner.Run(["sweep", scene, "--vary", "metric.spin=0,0.9", "--out", dir.File("sweep"), "--emit", "k8s", "--image", "img", "--claim", "c",
            "--mount", dir.Path, .. Small]);
        Assert.True(r.ExitCode == 0, r.ToString());
        using var doc = JsonDocument.Parse(r.StdOut);
        JsonElement job = doc.RootElement.GetProperty("items")[0];
        Assert.Equal(1, doc.RootElement.GetProperty("items").GetArrayLength());
        Assert.Equal("Indexed", job.GetProperty("spec").GetProperty("completionMode").GetString());
        Assert.Equal(2, job.GetProperty("spec").GetProperty("completions").GetInt32());
        string[] command = job.GetProperty("spec").GetProperty("template").GetProperty("spec").GetProperty("containers")[0].GetProperty("command")
            .EnumerateArray().Select(w => w.GetString()!).ToArray();
        for (int i = 0; i < 2; i++)
        {
            Environment.SetEnvironmentVariable("JOB_COMPLETION_INDEX", $"{i}");
            try { Assert.Equal(0, CliRunner.Run(command[1..]).ExitCode); }
            finally { Environment.SetEnvironmentVariable("JOB_COMPLETION_INDEX", null); }
        }
        string[] lines = File.ReadAllLines(Path.Combine(dir.Path, "sweep", "index.csv"));
        int hash = Array.IndexOf(lines[0].Split(','), "config_hash");
        Assert.Equal(3, lines.Length);
        foreach (string line in lines.Skip(1))
        {
            string[] row = line.Split(',');
            Assert.Equal(row[hash], PngText.Read(Path.Combine(dir.Path, "sweep", row[1]))["xprimeray.config_hash"]);
        }
    }
}

internal static class JsonWalk
{
    /// <summary>Every property of the document, depth first.</summary>
    public static System.Collections.Generic.IEnumerable<JsonProperty> Descendants(this JsonElement e)
    {
        if (e.ValueKind == JsonValueKind.Object)
            foreach (JsonProperty p in e.EnumerateObject())
            {
                yield return p;
                foreach (JsonProperty q in p.Value.Descendants()) yield return q;
            }
        else if (e.ValueKind == JsonValueKind.Array)
            foreach (JsonElement c in e.EnumerateArray())
                foreach (JsonProperty q in c.Descendants()) yield return q;
    }
}
