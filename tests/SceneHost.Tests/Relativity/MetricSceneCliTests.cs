using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.Json;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// The command line's promises, checked on metric scenes (black hole, wormhole) as on GRIN ones: one pipeline, so the
/// same flags work — interrupts, time budgets, both backends, thread counts, debug rays and every AOV.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class MetricSceneCliTests(ITestOutputHelper output)
{
    private static CliResult Render(string scene, OutputFolder dir, string name, params string[] extra)
    {
        CliResult r = CliRunner.Run(["render", BundledScenes.Scene(scene), "-o", dir.File(name + ".png"), .. extra]);
        Assert.True(r.ExitCode == 0, r.ToString());
        return r;
    }

    /// <summary>
    /// Ctrl-C as a terminal sends it, to the process group, in the middle of a Kerr render: exit 130, a valid PNG whose
    /// text says how many rows it holds (fewer than all, more than none), and stats that agree. Stderr is a pipe here,
    /// so the render also shows its plain progress lines, which is when the signal goes.
    /// </summary>
    [Fact]
    public void SigintToTheProcessGroupMidRenderExits130WithAValidPartialImage()
    {
        if (!CliProcess.Supported) { output.WriteLine("skipped: needs Linux and setsid"); return; }
        using var dir = new OutputFolder();
        // Large enough that the render is far from done at its first progress line (~2 s in) on a fast machine too:
        // the interrupt stops it there, so the size costs nothing beyond that.
        const int size = 1536;
        using var cli = new CliProcess("render", BundledScenes.Scene("kerr-disk"), "-o", dir.File("int.png"), "--width", $"{size}", "--height",
            $"{size}", "--threads", "2", "--stats", dir.File("int.json"));
        Assert.True(cli.WaitForLine("rendering kerr-disk: ", TimeSpan.FromSeconds(120)),
            "no progress line before the render ended (make the film larger if the machine is this fast):\n" + cli.StdErr);
        cli.Interrupt();
        int code = cli.WaitForExit(TimeSpan.FromSeconds(120));
        output.WriteLine(cli.StdErr);
        Assert.Equal(130, code);
        Assert.DoesNotContain("   at ", cli.StdErr);
        Assert.Contains("interrupted: 0/1 sample passes complete", cli.StdErr);
        var png = PngImage.Load(dir.File("int.png"));
        Assert.Equal((size, size), (png.Width, png.Height));
        string[] rows = PngText.Read(dir.File("int.png"))["xprimeray.rows"].Split('/');
        int done = int.Parse(rows[0]);
        Assert.True(done > 0 && done < size && rows[1] == $"{size}", $"rows {string.Join('/', rows)}");
        using var stats = JsonDocument.Parse(File.ReadAllBytes(dir.File("int.json")));
        Assert.Equal(done, stats.RootElement.GetProperty("rows_done").GetInt32());
    }

    /// <summary>A time budget renders a metric scene progressively and stops with a valid image after whole sample passes.</summary>
    [Fact]
    public void TimeBudgetStopsAMetricRenderAfterWholeSamplePasses()
    {
        using var dir = new OutputFolder();
        // 16×16 passes take milliseconds: a 2 s budget finishes some, never all 10⁵.
        CliResult r = Render("kerr-disk", dir, "tb", "--width", "16", "--height", "16", "--spp", "100000", "--time-budget", "2", "--threads", "2");
        Assert.Contains("time budget of 2 s reached: ", r.StdErr);
        string passes = r.StdErr.Split("reached: ")[1].Split(' ')[0];
        int done = int.Parse(passes.Split('/')[0]);
        Assert.True(done >= 1 && done < 100000, passes);
        var png = PngImage.Load(dir.File("tb.png"));
        Assert.Equal((16, 16), (png.Width, png.Height));
        Assert.Contains(png.Rgb, v => v > 0); // the disk is in view
    }

    public static IEnumerable<object[]> MetricScenes() => [["kerr-disk"], ["kerr-lens"], ["wormhole"], ["gordon-flow"], ["luneburg"]];

    /// <summary>
    /// Legacy (Pass-2 deferred and serial, as a host physics engine needs) and Core (Pass-2 on each segment as it is
    /// produced) write the same bytes: PNG, linear image and every AOV, on a black hole, a wormhole (two skies) and a
    /// moving medium (Gordon geodesics); and a different thread count changes nothing either.
    /// </summary>
    [Theory]
    [MemberData(nameof(MetricScenes))]
    public void BackendsAndThreadCountsWriteTheSameBytes(string scene)
    {
        using var dir = new OutputFolder();
        string[] Outputs(string tag) =>
        [
            "--width", "48", "--height", "32", "--spp", "2", "--linear", dir.File(tag + ".pfm"),
            .. Aovs.SelectMany(a => new[] { "--aov", $"{a}={dir.File($"{tag}-{a}.npy")}" }),
        ];
        Render(scene, dir, "core", [.. Outputs("core"), "--threads", "2"]);
        Render(scene, dir, "legacy", [.. Outputs("legacy"), "--backend", "legacy", "--threads", "2"]);
        Render(scene, dir, "one", [.. Outputs("one"), "--threads", "1"]);
        foreach (string other in new[] { "legacy", "one" })
        {
            // Byte for byte but for the recorded command line, which differs (--backend, --threads, output names).
            Assert.Equal(PngText.ChunksBesidesCommandLine(dir.File("core.png")), PngText.ChunksBesidesCommandLine(dir.File(other + ".png")));
            Assert.Equal(File.ReadAllBytes(dir.File("core.pfm")), File.ReadAllBytes(dir.File(other + ".pfm")));
            foreach (string a in Aovs)
                Assert.True(File.ReadAllBytes(dir.File($"core-{a}.npy")).SequenceEqual(File.ReadAllBytes(dir.File($"{other}-{a}.npy"))), $"{scene}: AOV {a} differs ({other})");
        }
    }

    private static readonly string[] Aovs = AovNames();

    private static string[] AovNames() => XPrimeRay.SceneHost.Rendering.AovWriter.Names.Keys.ToArray();

    /// <summary>
    /// Every AOV means something on a Kerr frame: termination shows sky (0), disk (1) and horizon (4); disk pixels have a
    /// positive path length, no instance, the disk plane's normal (±z, the spin axis) and a finite g; sky pixels a finite g;
    /// the horizon none (NaN); steps count the integration; nothing leaves the scene's universe.
    /// </summary>
    [Fact]
    public void EveryAovDescribesTheKerrFrame()
    {
        using var dir = new OutputFolder();
        var args = new List<string> { "--width", "48", "--height", "48" };
        foreach (string a in Aovs) { args.Add("--aov"); args.Add($"{a}={dir.File(a + ".npy")}"); }
        Render("kerr-disk", dir, "kerr", [.. args]);
        byte[] term = Npy<byte>(dir, "termination");
        float[] path = Npy<float>(dir, "path_length"), normal = Npy<float>(dir, "normal"), g = Npy<float>(dir, "frequency_ratio");
        int[] instance = Npy<int>(dir, "instance_id"), steps = Npy<int>(dir, "steps");
        byte[] universe = Npy<byte>(dir, "universe");
        Assert.Contains((byte)0, term); Assert.Contains((byte)1, term); Assert.Contains((byte)4, term);
        for (int p = 0; p < term.Length; p++)
        {
            Assert.Equal(-1, instance[p]);
            Assert.True(steps[p] > 0, $"pixel {p}: {steps[p]} steps");
            Assert.Equal(0, universe[p]);
            switch (term[p])
            {
                case 1:
                    Assert.True(path[p] > 50, $"disk pixel {p}: path {path[p]}");
                    Assert.True(Math.Abs(Math.Abs(normal[3 * p + 2]) - 1) < 1e-6 && normal[3 * p] == 0 && normal[3 * p + 1] == 0, $"disk pixel {p}: normal");
                    Assert.True(float.IsFinite(g[p]) && g[p] > 0, $"disk pixel {p}: g = {g[p]}");
                    break;
                case 0:
                    Assert.Equal(-1, path[p]);
                    Assert.True(float.IsFinite(g[p]) && g[p] > 0, $"sky pixel {p}: g = {g[p]}");
                    break;
                case 4:
                    Assert.True(float.IsNaN(g[p]), $"horizon pixel {p}: g = {g[p]}");
                    break;
            }
        }
    }

    /// <summary>
    /// A mesh behind a Schwarzschild hole (the bundled torus, 8 M across at x = −25) seen lensed: mesh hits in a metric
    /// scene carry their triangle (primitive_id), barycentrics, instance and a unit normal, as in flat scenes.
    /// </summary>
    [Fact]
    public void MeshHitsInAMetricSceneCarryTheirTriangleAndNormal()
    {
        using var dir = new OutputFolder();
        File.Copy(Path.Combine(BundledScenes.Folder, "meshes", "torus.obj"), dir.File("torus.obj"));
        if (File.Exists(Path.Combine(BundledScenes.Folder, "meshes", "torus.mtl"))) File.Copy(Path.Combine(BundledScenes.Folder, "meshes", "torus.mtl"), dir.File("torus.mtl"));
        string scene = dir.WriteScene("s.json", """
            { "format": "xprimeray-scene/1",
              "camera": { "position": [40, 0, 3], "lookAt": [0, 0, 0], "up": [0, 0, 1], "fovY": 30, "resolution": [40, 40] },
              "meshes": { "torus": { "file": "torus.obj" } },
              "objects": [ { "name": "torus", "type": "mesh", "mesh": "torus", "transform": { "position": [-25, 0, 0], "rotation": [0, 0, 90], "scale": 8 } } ],
              "metric": { "type": "Schwarzschild", "escapeRadius": 100 } }
            """);
        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("m.png"), "--aov", $"primitive_id={dir.File("p.npy")}", "--aov", $"normal={dir.File("n.npy")}",
            "--aov", $"instance_id={dir.File("i.npy")}", "--aov", $"barycentrics={dir.File("b.npy")}");
        Assert.True(r.ExitCode == 0, r.ToString());
        int[] prim = Npy<int>(dir, "p"), inst = Npy<int>(dir, "i");
        float[] n = Npy<float>(dir, "n"), bary = Npy<float>(dir, "b");
        int hits = 0;
        for (int p = 0; p < prim.Length; p++)
        {
            if (prim[p] < 0) { Assert.Equal(-1, inst[p]); continue; }
            hits++;
            Assert.Equal(0, inst[p]);
            double len = Math.Sqrt(n[3 * p] * n[3 * p] + n[3 * p + 1] * n[3 * p + 1] + n[3 * p + 2] * n[3 * p + 2]);
            Assert.True(Math.Abs(len - 1) < 1e-5, $"pixel {p}: normal length {len}");
            Assert.True(bary[2 * p] >= 0 && bary[2 * p + 1] >= 0 && bary[2 * p] + bary[2 * p + 1] <= 1 + 1e-6, $"pixel {p}: barycentrics");
        }
        output.WriteLine($"{hits} mesh pixels");
        Assert.True(hits > 20, $"only {hits} pixels see the lensed torus");
    }

    /// <summary>The wormhole's universe AOV marks the rays that end beyond the throat (the far sky), and only those.</summary>
    [Fact]
    public void UniverseAovMarksTheWormholesFarSide()
    {
        using var dir = new OutputFolder();
        // The universe AOV is the centre ray's: ray footprints (which only filter lookups) are off, a third of the rays.
        Render("wormhole", dir, "w", "--width", "48", "--height", "36", "--aov", $"universe={dir.File("u.npy")}", "--set", "film.footprints=false");
        byte[] u = Npy<byte>(dir, "u");
        int far = u.Count(v => v == 1);
        output.WriteLine($"{far} of {u.Length} pixels end on the far side");
        Assert.True(far > 20 && far < u.Length / 2, $"{far} far-side pixels");
        Assert.Equal(0, u[0]); // the corner looks away from the throat
        Assert.Equal(1, u[18 * 48 + 24]); // the centre looks straight through it
    }

    /// <summary>
    /// Debug rays of a metric scene are geodesics in scene space: the chain starts at the camera, is continuous, bends
    /// (the hole lenses it), and a disk hit ends on the equatorial plane inside the disk's radii.
    /// </summary>
    [Fact]
    public void DebugPixelsRecordGeodesicChainsInSceneSpace()
    {
        using var dir = new OutputFolder();
        // Debug rays and terminations are the centre rays': ray footprints (which only filter lookups) are off in both renders.
        Render("kerr-disk", dir, "plain", "--width", "64", "--height", "64", "--aov", $"termination={dir.File("t.npy")}", "--set", "film.footprints=false");
        byte[] term = Npy<byte>(dir, "t");
        int disk = Enumerable.Range(0, term.Length).First(p => term[p] == 1);
        (int x, int y) = (disk % 64, disk / 64);
        Render("kerr-disk", dir, "dbg", "--width", "64", "--height", "64", "--debug-pixel", $"{x},{y}", "--debug-pixel", "0,0",
            "--polylines", dir.File("rays.json"), "--overlay", dir.File("overlay.png"), "--set", "film.footprints=false");
        Assert.NotEqual(PngImage.Load(dir.File("plain.png")).Rgb, PngImage.Load(dir.File("overlay.png")).Rgb);
        using var doc = JsonDocument.Parse(File.ReadAllBytes(dir.File("rays.json")));
        JsonElement[] rays = doc.RootElement.GetProperty("rays").EnumerateArray().ToArray();
        Assert.Equal(2, rays.Length);
        JsonElement hit = rays.Single(r => r.GetProperty("x").GetInt32() == x && r.GetProperty("y").GetInt32() == y);
        double[][] points = hit.GetProperty("points").EnumerateArray().Select(p => p.EnumerateArray().Select(v => v.GetDouble()).ToArray()).ToArray();
        Assert.True(points.Length > 10, $"{points.Length} points");
        Assert.True(Dist(points[0], [98.4808, 0, 17.3648]) < 1e-9, "the chain does not start at the camera");
        double[] end = hit.GetProperty("hit").GetProperty("position").EnumerateArray().Select(v => v.GetDouble()).ToArray();
        Assert.True(Math.Abs(end[2]) < 1e-6, $"disk hit at z = {end[2]}");
        double rho = Math.Sqrt(end[0] * end[0] + end[1] * end[1]);
        Assert.True(rho > 5.9 && rho < 20.1, $"disk hit at cylindrical radius {rho}");
        // Lensed: the chain's turning (angle between first and last chord) is far above rounding.
        double[] d0 = Sub(points[1], points[0]), d1 = Sub(points[^1], points[^2]);
        double cos = Dot(d0, d1) / Math.Sqrt(Dot(d0, d0) * Dot(d1, d1));
        Assert.True(cos < 0.999, $"the chain is straight (cos {cos})");
        Assert.All(hit.GetProperty("universes").EnumerateArray(), u => Assert.Equal(0, u.GetInt32()));
    }

    /// <summary>Camera set-ups no observer survives are refused before rendering, with trace's message and nothing written.</summary>
    [Theory]
    [InlineData("[1.5, 0, 0]", """{ "type": "Schwarzschild" }""", "inside the Schwarzschild horizon")]
    [InlineData("[1.0, 0, 0.001]", """{ "type": "Kerr", "spin": 1, "observer": { "kind": "zamo" } }""", "inside the Kerr horizon")]
    [InlineData("[1.9, 0, 0]", """{ "type": "Kerr", "spin": 0.9 }""", "use the zamo observer")]
    [InlineData("[0, 0, 0]", """{ "type": "Ellis" }""", "has no point in the Ellis metric's chart")]
    [InlineData("[0.5, 0, 0]", """{ "type": "Interstellar" }""", "inside the wormhole throat")]
    [InlineData("[0, 0, 10]", """{ "type": "Ellis" }""", "lies on the spin axis")]
    public void ImpossibleCameraSetUpsAreRefusedBeforeRendering(string position, string metric, string expected)
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("s.json", $$"""
            { "format": "xprimeray-scene/1",
              "camera": { "position": {{position}}, "lookAt": [10, 10, 0], "up": [0, 0, 1], "resolution": [16, 16] },
              "metric": {{metric}} }
            """);
        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"));
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains(expected, r.StdErr);
        Assert.DoesNotContain("   at ", r.StdErr);
        Assert.DoesNotContain("internal error", r.StdErr);
        dir.AssertOnly(["s.json"]);
    }

    private static T[] Npy<T>(OutputFolder dir, string name) where T : unmanaged
    {
        byte[] file = File.ReadAllBytes(dir.File(name + ".npy"));
        var h = NpyHeader.Parse(file);
        return System.Runtime.InteropServices.MemoryMarshal.Cast<byte, T>(file.AsSpan(h.DataOffset)).ToArray();
    }

    private static double[] Sub(double[] a, double[] b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    private static double Dot(double[] a, double[] b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    private static double Dist(double[] a, double[] b) => Math.Sqrt(Dot(Sub(a, b), Sub(a, b)));
}
