using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Runtime.InteropServices;
using System.Text;
using System.Text.Json;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// What a successful <c>render</c> writes, checked with decoders and parsers written independently of the writers:
/// StbImageSharp for the PNG, hand-parsed PFM and .npy headers, System.Text.Json for the stats.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliRenderOutputTests
{
    private const int W = 40, H = 24;

    private static CliResult Render(OutputFolder dir, params string[] extra)
    {
        string[] args = ["render", BundledScenes.Scene("luneburg"), "-o", dir.File("out.png"), "--width", "40", "--height", "24", .. extra];
        CliResult r = CliRunner.Run(args);
        Assert.True(r.ExitCode == 0, r.ToString());
        return r;
    }

    /// <summary>The film of the same render, in-process (renders are deterministic: see DeterminismTests).</summary>
    private static float[] ReferenceRadiance(OutputFolder dir, int spp = 1) =>
        HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = BundledScenes.Scene("luneburg"), OutputPng = dir.File("reference.png"), Width = W, Height = H, SamplesPerPixel = spp,
        }).Film.Radiance;

    [Fact]
    public void PngHasRequestedSizeAndTextMetadata()
    {
        using var dir = new OutputFolder();
        CliResult r = Render(dir, "--spp", "2", "--seed", "7");

        var png = PngImage.Load(dir.File("out.png"));
        Assert.Equal((W, H), (png.Width, png.Height));
        // A lit scene is neither all black nor one flat colour.
        Assert.True(png.Rgb.Distinct().Count() > 16, "the image is (nearly) flat");

        Dictionary<string, string> text = PngText.Read(dir.File("out.png"));
        Assert.StartsWith("xPRIMEray ", text["Software"]);
        Assert.Equal("luneburg.json", text["Source"]);
        Assert.Equal("luneburg", text["xprimeray.scene"]);
        Assert.Equal("DOPRI5", text["xprimeray.integrator"]); // luneburg's own
        Assert.Equal("2", text["xprimeray.spp"]);
        Assert.Equal("7", text["xprimeray.seed"]);
        Assert.Equal($"{H}/{H}", text["xprimeray.rows"]);

        Assert.Contains($"rendered luneburg: {W}x{H}, 2 spp, rows {H}/{H}", r.StdErr);
        Assert.Contains("wrote " + dir.File("out.png"), r.StdErr);
        dir.AssertOnly(["out.png"]);
    }

    [Fact]
    public void QuietPrintsNothing()
    {
        using var dir = new OutputFolder();
        CliResult r = Render(dir, "-q");
        Assert.Equal("", r.StdOut + r.StdErr);
    }

    [Fact]
    public void PfmHoldsTheFilmRadianceBitForBit()
    {
        using var dir = new OutputFolder();
        Render(dir, "--linear", dir.File("out.pfm"), "-q");

        byte[] file = File.ReadAllBytes(dir.File("out.pfm"));
        // PFM: "PF" (colour), "W H", scale (negative = little-endian), each on its own line, then float32 RGB, bottom row first.
        string header = $"PF\n{W} {H}\n";
        Assert.Equal(header, Encoding.ASCII.GetString(file, 0, header.Length));
        int scaleEnd = Array.IndexOf(file, (byte)'\n', header.Length);
        double scale = double.Parse(Encoding.ASCII.GetString(file, header.Length, scaleEnd - header.Length), CultureInfo.InvariantCulture);
        Assert.True(scale < 0, "PFM scale must be negative (little-endian)");
        ReadOnlySpan<float> data = MemoryMarshal.Cast<byte, float>(file.AsSpan(scaleEnd + 1));
        Assert.Equal(W * H * 3, data.Length);

        float[] film = ReferenceRadiance(dir);
        for (int y = 0; y < H; y++)
        {
            ReadOnlySpan<float> fileRow = data.Slice((H - 1 - y) * W * 3, W * 3);
            Assert.True(fileRow.SequenceEqual(film.AsSpan(y * W * 3, W * 3)), $"film row {y} differs in the PFM");
        }
    }

    [Fact]
    public void HdrHoldsTheFilmRadianceToRgbePrecision()
    {
        using var dir = new OutputFolder();
        Render(dir, "--linear", dir.File("out.hdr"), "-q");

        byte[] file = File.ReadAllBytes(dir.File("out.hdr"));
        // The header runs up to the resolution line; provenance lines (one per single-line entry) come first.
        string head = Encoding.UTF8.GetString(file, 0, Math.Min(file.Length, 4000));
        head = head[..(head.IndexOf("\n-Y ", StringComparison.Ordinal) + 40)];
        Assert.StartsWith("#?RADIANCE\n", head);
        Assert.Contains("FORMAT=32-bit_rle_rgbe\n", head);
        Assert.Contains($"\n-Y {H} +X {W}\n", head);
        Assert.Contains("\nxprimeray.config_hash=", head);
        Assert.Contains("\nxprimeray.command_line=xprimeray render ", head);

        LinearRgbImage image = ImageLoader.Load(dir.File("out.hdr"));
        Assert.Equal((W, H), (image.Width, image.Height));
        float[] film = ReferenceRadiance(dir);
        for (int p = 0; p < W * H; p++)
        {
            // RGBE shares one exponent per pixel with 8-bit mantissas: the step is at most max(r,g,b)/128.
            float max = Math.Max(film[3 * p], Math.Max(film[3 * p + 1], film[3 * p + 2]));
            for (int c = 0; c < 3; c++)
                Assert.True(Math.Abs(image.Pixels[3 * p + c] - film[3 * p + c]) <= max / 128 + 1e-30,
                    $"pixel {p} channel {c}: {image.Pixels[3 * p + c]} vs {film[3 * p + c]}");
        }
    }

    [Fact]
    public void EveryAovIsANpyArrayOfTheDocumentedShapeAndDtype()
    {
        using var dir = new OutputFolder();
        var expected = new Dictionary<string, (string Descr, int[] Shape, int ItemSize)>
        {
            ["termination"] = ("|u1", [H, W], 1),
            ["path_length"] = ("<f4", [H, W], 4),
            ["normal"] = ("<f4", [H, W, 3], 4),
            ["instance_id"] = ("<i4", [H, W], 4),
            ["steps"] = ("<i4", [H, W], 4),
            ["primitive_id"] = ("<i4", [H, W], 4),
            ["barycentrics"] = ("<f4", [H, W, 2], 4),
            ["refinements"] = ("<i4", [H, W], 4),
            ["frequency_ratio"] = ("<f4", [H, W], 4),
            ["universe"] = ("|u1", [H, W], 1),
        };
        Assert.Equal(expected.Keys.Order(), AovWriter.Names.Keys.Order());
        string[] aovArgs = expected.Keys.SelectMany(n => new[] { "--aov", $"{n}={dir.File(n + ".npy")}" }).ToArray();

        Render(dir, [.. aovArgs, "--stats", dir.File("stats.json"), "-q"]);

        var data = new Dictionary<string, byte[]>();
        foreach (var (name, (descr, shape, itemSize)) in expected)
        {
            byte[] file = File.ReadAllBytes(dir.File(name + ".npy"));
            var header = NpyHeader.Parse(file);
            Assert.Equal(descr, header.Descr);
            Assert.False(header.FortranOrder);
            Assert.Equal(shape, header.Shape);
            Assert.Equal(0, header.DataOffset % 64); // the .npy format pads the header so the data starts 64-byte aligned
            Assert.Equal(header.ElementCount * itemSize, file.Length - header.DataOffset);
            data[name] = file[header.DataOffset..];
        }

        // The AOVs describe the same rays, so they must agree with each other pixel by pixel.
        byte[] termination = data["termination"];
        ReadOnlySpan<float> pathLength = MemoryMarshal.Cast<byte, float>(data["path_length"]);
        ReadOnlySpan<float> normal = MemoryMarshal.Cast<byte, float>(data["normal"]);
        ReadOnlySpan<int> instance = MemoryMarshal.Cast<byte, int>(data["instance_id"]);
        ReadOnlySpan<int> steps = MemoryMarshal.Cast<byte, int>(data["steps"]);
        int hits = 0;
        for (int p = 0; p < W * H; p++)
        {
            Assert.InRange(termination[p], 0, 5);
            Assert.True(steps[p] >= 1, $"pixel {p}: a ray takes at least one step");
            bool hit = termination[p] == 1;
            if (hit)
            {
                hits++;
                // luneburg.json has three objects: floor, backWall, ball.
                Assert.InRange(instance[p], 0, 2);
                // The camera sits 4 units in front of the back wall and 1.1 above the floor, so every hit is farther than 1.
                Assert.True(pathLength[p] > 1 && float.IsFinite(pathLength[p]), $"pixel {p}: path length {pathLength[p]}");
                double len = Math.Sqrt(normal[3 * p] * normal[3 * p] + normal[3 * p + 1] * normal[3 * p + 1] + normal[3 * p + 2] * normal[3 * p + 2]);
                Assert.True(Math.Abs(len - 1) < 1e-5, $"pixel {p}: normal length {len}"); // float32 rounding of a unit vector
            }
            else
            {
                Assert.Equal(-1, instance[p]);
                Assert.Equal(-1f, pathLength[p]);
                Assert.Equal((0f, 0f, 0f), (normal[3 * p], normal[3 * p + 1], normal[3 * p + 2]));
            }
        }
        Assert.InRange(hits, 1, W * H - 1); // the sky shows above the back wall

        using var stats = JsonDocument.Parse(File.ReadAllBytes(dir.File("stats.json")));
        JsonElement counters = stats.RootElement.GetProperty("counters");
        // With 1 spp each pixel is one ray, so the hit counter and the termination AOV count the same rays.
        Assert.Equal(hits, counters.GetProperty("hits").GetInt64());
        // instance_id indexes the stats' instance table: luneburg.json's three objects, each once.
        string[] instances = stats.RootElement.GetProperty("instances").EnumerateArray().Select(e => e.GetString()!).ToArray();
        Assert.Equal(new[] { "objects/backWall", "objects/ball", "objects/floor" }, instances.Order(StringComparer.Ordinal).ToArray());
        // The bottom row looks 25° below the horizon from 1.1 above the floor, well in front of the wall and the ball.
        Assert.Equal("objects/floor", instances[instance[(H - 1) * W + W / 2]]);
        long stepSum = 0;
        foreach (int s in steps) stepSum += s;
        // Shadow rays' steps are in the total but in no pixel's step count.
        Assert.Equal(stepSum, counters.GetProperty("steps").GetInt64() - counters.GetProperty("secondary_steps").GetInt64());
        Assert.True(counters.GetProperty("secondary_steps").GetInt64() > 0, "diffuse hits trace shadow rays");
    }

    [Fact]
    public void ThreadCountGivesByteIdenticalPngThroughTheCli()
    {
        using var dir = new OutputFolder();
        string scene = BundledScenes.Scene("luneburg");
        Assert.Equal(0, CliRunner.Run("render", scene, "-o", dir.File("t1.png"), "--width", "40", "--height", "24", "--spp", "4", "--seed", "5", "--threads", "1", "-q").ExitCode);
        Assert.Equal(0, CliRunner.Run("render", scene, "-o", dir.File("t2.png"), "--width", "40", "--height", "24", "--spp", "4", "--seed", "5", "--threads", "2", "-q").ExitCode);
        // The two command lines differ (--threads), so the recorded command line is the only chunk allowed to differ.
        Assert.Equal(PngText.ChunksBesidesCommandLine(dir.File("t1.png")), PngText.ChunksBesidesCommandLine(dir.File("t2.png")));
    }

    [Theory]
    [InlineData(1)]
    [InlineData(3)]
    public void StatsJsonHasCountersStagesAndOneRayPerSample(int spp)
    {
        using var dir = new OutputFolder();
        Render(dir, "--spp", spp.ToString(CultureInfo.InvariantCulture), "--stats", dir.File("stats.json"), "--threads", "2", "-q");

        using var doc = JsonDocument.Parse(File.ReadAllBytes(dir.File("stats.json")));
        JsonElement root = doc.RootElement;
        Assert.Equal("luneburg", root.GetProperty("name").GetString());
        Assert.Equal(W, root.GetProperty("width").GetInt32());
        Assert.Equal(H, root.GetProperty("height").GetInt32());
        Assert.Equal(spp, root.GetProperty("samples_per_pixel").GetInt32());
        Assert.Equal(2, root.GetProperty("threads").GetInt32());
        Assert.Equal(H, root.GetProperty("rows_done").GetInt32());
        Assert.Equal(0, root.GetProperty("nan_pixels").GetInt32());

        JsonElement c = root.GetProperty("counters");
        long rays = c.GetProperty("rays").GetInt64();
        Assert.Equal((long)W * H * spp, rays);
        foreach (string key in new[] { "steps", "segments", "candidates", "hits", "escaped", "max_steps", "numerical_failures", "rejected_steps" })
            Assert.True(c.GetProperty(key).GetInt64() >= 0, key);
        // In this scene every ray ends on geometry or in the sky (no step or segment budget is reached), so the
        // end-of-ray counters partition the rays.
        Assert.Equal(rays, c.GetProperty("hits").GetInt64() + c.GetProperty("escaped").GetInt64()
            + c.GetProperty("max_steps").GetInt64() + c.GetProperty("numerical_failures").GetInt64());
        Assert.True(c.GetProperty("steps").GetInt64() >= rays, "every ray takes at least one step");

        JsonElement stages = root.GetProperty("stage_ms");
        foreach (string stage in new[] { "load", "snapshot", "trace", "output" })
            Assert.True(stages.GetProperty(stage).GetDouble() >= 0, stage);
        // Loading the scene file comes before everything else, on one thread, so it is part of the wall time. (Other
        // stages are summed over tasks that may overlap, so their sum may exceed it.)
        double wallMs = root.GetProperty("wall_seconds").GetDouble() * 1000;
        Assert.True(stages.GetProperty("load").GetDouble() <= wallMs + 1, $"load stage exceeds the wall time {wallMs} ms");

        Assert.Equal(new[] { dir.File("out.png") }, root.GetProperty("outputs").EnumerateArray().Select(e => e.GetString()!).ToArray());
    }
}
