using System.IO;
using System.Text.Json;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Validation;

/// <summary>Research Mode through the headless renderer: determinism and the configuration hash in every output.</summary>
public class ResearchModeRenderTests
{
    private static RenderOutcome Render(TempDirectory dir, string name, int threads, ResearchModeConfig research) =>
        HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = BundledScenes.Scene("luneburg"), OutputPng = dir.File(name + ".png"), StatsJson = dir.File(name + ".json"),
            Width = 48, Height = 27, SamplesPerPixel = 3, Threads = threads, Research = research,
        });

    [Fact]
    public void DeterministicModeGivesIdenticalBytesAcrossRunsAndThreadCounts()
    {
        using var dir = new TempDirectory();
        var research = new ResearchModeConfig { Enabled = true, Preset = ResearchPreset.Validate, DeterministicMode = true };
        RenderOutcome a = Render(dir, "a", 1, research);
        RenderOutcome b = Render(dir, "b", 2, research);
        RenderOutcome c = Render(dir, "c", 2, research);
        byte[] pa = File.ReadAllBytes(dir.File("a.png"));
        Assert.Equal(pa, File.ReadAllBytes(dir.File("b.png")));
        Assert.Equal(pa, File.ReadAllBytes(dir.File("c.png")));
        Assert.Equal(a.Config!.Hash, b.Config!.Hash);
        Assert.Equal(a.Film.Radiance, c.Film.Radiance);
    }

    [Fact]
    public void HashAndEffectiveConfigGoIntoThePngAndTheStats()
    {
        using var dir = new TempDirectory();
        RenderOutcome o = Render(dir, "x", 2, new ResearchModeConfig { Enabled = true, Preset = ResearchPreset.Validate });
        var text = PngText.Read(dir.File("x.png"));
        Assert.Equal(o.Config!.Hash, text["xprimeray.config_hash"]);
        Assert.Equal(o.Config.CanonicalText, text["xprimeray.config"]);
        using var stats = JsonDocument.Parse(File.ReadAllBytes(dir.File("x.json")));
        Assert.Equal(o.Config.Hash, stats.RootElement.GetProperty("config_hash").GetString());
        Assert.Equal("DOPRI5", stats.RootElement.GetProperty("effective_config").GetProperty("raymarch.integrator").GetString());
        // The preset changes effective values, so it must change the hash.
        RenderOutcome off = Render(dir, "y", 2, new ResearchModeConfig());
        Assert.NotEqual(o.Config.Hash, off.Config!.Hash);
    }
}
