using System;
using System.Linq;
using System.Text.Json;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// GRIN fields in a metric scene are a Gordon medium on the curved spacetime (docs/GORDON.md): rendered and traced, never
/// dropped; refused where they cannot be (a medium at rest inside an ergoregion, a wormhole chart). The physics oracles
/// (far-field GRIN limit, optical-metric orbits, shifted photon sphere) are in RendererCore.Tests/Gordon.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class MetricMediaSceneTests(ITestOutputHelper output)
{
    private static FilmBuffer Render(SceneDescription s) => FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, new RenderStats());

    /// <summary>kerr-lens with and without its lens: the lens's patch of the image changes, nothing far from it does, and the configuration says a medium ran.</summary>
    [Fact]
    public void TheLensInKerrLensBendsLightAroundTheHole()
    {
        SceneDescription s = SceneLoading.Load(BundledScenes.Scene("kerr-lens"));
        // Without ray footprints (a third of the rays): the test asks whether and where the medium bends the centre rays;
        // footprints only filter each pixel's lookup over its neighbourhood and decide neither.
        s = s with { Camera = s.Camera with { Width = 64, Height = 64 }, Render = s.Render with { Footprints = false } };
        FilmBuffer with = Render(s), without = Render(s with { Fields = [] });
        int changed = 0, changedLeftHalf = 0;
        for (int p = 0; p < 64 * 64; p++)
        {
            bool differs = Enumerable.Range(0, 3).Any(c => Math.Abs(with.Radiance[3 * p + c] - without.Radiance[3 * p + c]) > 1e-3);
            if (!differs) continue;
            changed++;
            if (p % 64 < 32) changedLeftHalf++;
        }
        output.WriteLine($"{changed} pixels changed by the lens, {changedLeftHalf} of them in the left half");
        // The lens (radius 6 at 40 M from the camera) spans ~17° of the 28° view, right of centre.
        Assert.True(changed > 200, $"only {changed} pixels changed: the lens was dropped?");
        Assert.True(changedLeftHalf < changed / 10, $"{changedLeftHalf} of {changed} changed pixels are far from the lens");
        EffectiveConfig c = HeadlessRenderer.ResolveConfig(new RenderRequest { ScenePath = BundledScenes.Scene("kerr-lens"), OutputPng = "x.png" });
        Assert.Equal("1 GRIN field as a Gordon medium", c.Values["metric.media"]);
    }

    /// <summary>
    /// The flat limit at scene level: a Luneburg lens in a Minkowski metric scene (geodesics of ĝ = η + (1 − 1/n²)uu) and the
    /// same lens in a GRIN scene (the ray equation), both DOPRI5 at 1e-9, see the same picture of a checkered wall (48², which with footprints costs what 64² did without): Gordon's
    /// equivalence is exact for a medium at rest, so only integration error (≲ 1e-8) and pixels whose ray grazes a checker
    /// edge may differ. Both render with ray footprints (the default), so each scene's checker is filtered over its own
    /// transport's bundle: the filtered checker is a continuous function of the footprint box, and the two bundles agree to
    /// their integration error divided by the neighbour offset. Bounds: 0.5 % of the channels beyond 2/255 and no channel
    /// beyond 0.01 (a sixth of a checker step's contrast at this light). Measured: none beyond 2/255, worst 6.1e-4. Before
    /// the checker filter cut its box at every jump, the choice of which edge it summed exactly flipped on a 1e-15
    /// difference of the two bundles and edges differed by 0.076.
    /// </summary>
    [Fact]
    public void ALensInMinkowskiSpacetimeRendersAsTheGrinLens()
    {
        using var dir = new OutputFolder();
        string Scene(string metric) => dir.WriteScene($"s{metric.Length}.json", $$"""
            { "format": "xprimeray-scene/1",
              "camera": { "position": [0, 0, 6], "lookAt": [0, 0, 0], "fovY": 30, "resolution": [48, 48] },
              "fields": [ { "name": "lens", "profile": "Luneburg", "rOuter": 1 } ],
              "materials": { "wall": { "baseColor": [0.9, 0.9, 0.9], "checker": { "color": [0.1, 0.1, 0.1], "scale": 0.25 } } },
              "objects": [ { "type": "box", "name": "wall", "center": [0, 0, -3], "size": [8, 8, 0.2], "material": "wall" } ],
              "background": { "type": "solid", "color": [0, 0, 0] },
              {{metric}}
            }
            """);
        string grin = Scene("""
            "render": { "integrator": "DOPRI5", "tolerance": 1e-9 }
            """);
        string gordon = Scene("""
            "metric": { "type": "Minkowski", "tolerance": 1e-9, "escapeRadius": 50 }
            """);
        FilmBuffer a = Render(SceneLoading.Load(grin)), b = Render(SceneLoading.Load(gordon));
        int over = 0;
        double worst = 0;
        for (int i = 0; i < a.Radiance.Length; i++)
        {
            double d = Math.Abs(a.Radiance[i] - b.Radiance[i]);
            worst = Math.Max(worst, d);
            if (d > 2.0 / 255) over++;
        }
        output.WriteLine($"{over} of {a.Radiance.Length} channels differ by > 2/255; worst {worst:E2}");
        Assert.True(over <= 0.005 * a.Radiance.Length, $"{over} channels differ");
        Assert.True(worst < 0.01, $"worst channel differs by {worst:E2}");
        Assert.Equal(a.Termination, b.Termination);
        // Scenario check: the lens shows (the Minkowski scene without it differs), so the agreement is the medium's.
        FilmBuffer bare = Render(SceneLoading.Load(gordon) with { Fields = [] });
        int lensed = Enumerable.Range(0, b.Radiance.Length).Count(i => Math.Abs(b.Radiance[i] - bare.Radiance[i]) > 2.0 / 255);
        output.WriteLine($"the lens changes {lensed} channels");
        Assert.True(lensed > 300, $"the lens changes only {lensed} channels");
    }

    [Theory]
    [InlineData("""{ "type": "Kerr", "spin": 0.9 }""", "[1.5, 0, 0]", "reaches into the ergoregion")]
    [InlineData("""{ "type": "Ellis" }""", "[4, 0, 0]", "Cartesian chart")]
    public void MediaThatCannotSitOnTheMetricAreRefused(string metric, string lensAt, string expected)
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("s.json", $$"""
            { "format": "xprimeray-scene/1",
              "camera": { "position": [30, 1, 3], "lookAt": [0, 0, 0], "up": [0, 0, 1], "resolution": [16, 16] },
              "fields": [ { "name": "lens", "profile": "Luneburg", "rOuter": 0.4, "transform": { "position": {{lensAt}} } } ],
              "metric": {{metric}} }
            """);
        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"));
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains(expected, r.StdErr);
        Assert.Contains(expected.StartsWith("reaches", StringComparison.Ordinal) ? "fields/lens" : "metric", r.StdErr);
        Assert.DoesNotContain("   at ", r.StdErr);
        dir.AssertOnly(["s.json"]);
        Assert.Equal(2, CliRunner.Run("trace", scene, "--from", "30,1,3", "--dir", "-1,0,0", "--json").ExitCode);
    }

    /// <summary>trace follows the same geodesics through the medium: a ray aimed through kerr-lens's lens leaves in another direction than without it.</summary>
    [Fact]
    public void TraceGoesThroughTheMedium()
    {
        using var dir = new OutputFolder();
        string withLens = BundledScenes.Scene("kerr-lens");
        string without = dir.WriteScene("nolens.json", System.IO.File.ReadAllText(withLens).Replace("\"fields\": [", "\"fields\": [], \"unused\": [")
            .Replace(", \"unused\": [\n    { \"name\": \"lens\", \"profile\": \"Luneburg\", \"rOuter\": 6, \"transform\": { \"position\": [60, 7, 10.5] } }\n  ]", ""));
        string[] ray = ["--from", "98.4808,0,17.3648", "--dir", "-0.948,0.271,-0.169", "--json"]; // 4 M off the lens centre (60, 7, 10.5)
        JsonElement a = CliRunner.TraceJson([withLens, .. ray]), b = CliRunner.TraceJson([without, .. ray]);
        double[] da = Vec(a, "final_direction"), db = Vec(b, "final_direction");
        double cos = da[0] * db[0] + da[1] * db[1] + da[2] * db[2];
        output.WriteLine($"with the lens {a.GetProperty("termination")} {string.Join(",", da)}; without {b.GetProperty("termination")} {string.Join(",", db)}");
        Assert.True(cos < 0.99, $"the lens turned the ray by only acos({cos})");
    }

    private static double[] Vec(JsonElement e, string name) => e.GetProperty(name).EnumerateArray().Select(v => v.GetDouble()).ToArray();
}
