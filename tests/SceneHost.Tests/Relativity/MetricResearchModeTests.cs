using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// Research Mode governs metric scenes: every metric setting in effect is part of the effective configuration, so
/// changing it changes the hash and — because it is really used — the render; presets and tiers act on the metric.
/// </summary>
public class MetricResearchModeTests(ITestOutputHelper output)
{
    private static RenderRequest Request(IEnumerable<string> set, ResearchModeConfig? research = null) => new()
    {
        ScenePath = BundledScenes.Scene("kerr-disk"), OutputPng = "unused.png", Width = 24, Height = 24,
        Overrides = ResearchOverrideParser.Parse(set), Research = research ?? new ResearchModeConfig(),
    };

    private static (EffectiveConfig Config, FilmBuffer Film) Render(IEnumerable<string> set, ResearchModeConfig? research = null)
    {
        EffectiveConfig c = HeadlessRenderer.ResolveConfig(Request(set, research));
        return (c, HeadlessRenderer.RenderFilm(c, BackendMode.Core, 2, null, new RenderStats()).Film);
    }

    /// <summary>A value of each setting of kerr-disk's metric that must change what is rendered (chosen where the setting acts).</summary>
    private static readonly Dictionary<string, string> Changed = new()
    {
        ["mass"] = "1.1", ["spin"] = "0.5", ["integrator"] = "RKF45", ["tolerance"] = "1e-5",
        // The adaptive first trial is the larger of step and a tenth of the radius (10 M at the camera), capped at
        // maxStepFraction of the radius: step acts once that cap is above it (see Context).
        ["step"] = "50", ["maxSteps"] = "60", ["escapeRadius"] = "150", ["horizonMargin"] = "0.3", ["maxStepFraction"] = "0.1",
        ["projectEvery"] = "3", ["observer.kind"] = "zamo", ["redshift"] = "false", ["disk.innerRadius"] = "8",
        ["disk.outerRadius"] = "15", ["disk.coloring"] = "Radius", ["disk.temperature"] = "4000", ["disk.intensity"] = "2",
        ["disk.pattern"] = "Spiral",
    };

    /// <summary>Settings under which a key acts, set on both sides of its comparison.</summary>
    private static readonly Dictionary<string, string[]> Context = new() { ["step"] = ["metric.maxStepFraction=1"] };

    [Fact]
    public void EveryMetricSettingChangesTheHashAndTheRender()
    {
        (EffectiveConfig baseConfig, _) = Render([]);
        string[] inEffect = MetricSettings.EffectiveValues(baseConfig.Scene.Metric!).Select(kv => kv.Key).ToArray();
        Assert.Equal(inEffect.Order(), Changed.Keys.Order());
        foreach (string key in inEffect)
            Assert.True(baseConfig.Values.ContainsKey("metric." + key), $"metric.{key} is not in the effective configuration");
        Assert.DoesNotContain(baseConfig.Values.Keys, k => k.StartsWith("raymarch.", StringComparison.Ordinal));
        foreach (var (key, value) in Changed)
        {
            string[] context = Context.GetValueOrDefault(key, []);
            (EffectiveConfig before, FilmBuffer baseFilm) = Render(context);
            (EffectiveConfig c, FilmBuffer f) = Render([.. context, $"metric.{key}={value}"]);
            Assert.NotEqual(before.Hash, c.Hash);
            bool differs = !f.Radiance.SequenceEqual(baseFilm.Radiance) || !f.StepCount.SequenceEqual(baseFilm.StepCount)
                || !f.Termination.SequenceEqual(baseFilm.Termination);
            output.WriteLine($"metric.{key}={value}: hash {c.Hash}, render {(differs ? "changed" : "UNCHANGED")}");
            Assert.True(differs, $"metric.{key}={value} changed the hash but not the render");
        }
    }

    /// <summary>PaperMatch on kerr-disk: Tier 2 on the metric's own settings, a different image, and a banner that says what ran.</summary>
    [Fact]
    public void PaperMatchTightensTheMetricAndSaysSo()
    {
        (EffectiveConfig off, FilmBuffer a) = Render([]);
        (EffectiveConfig pm, FilmBuffer b) = Render([], new ResearchModeConfig { Enabled = true, Preset = ResearchPreset.PaperMatch });
        Assert.Equal(IntegratorTier.Tier2_InvariantPreserving, pm.Tier);
        Assert.Equal("1E-10", pm.Values["metric.tolerance"]);
        Assert.Equal("DOPRI5", pm.Values["metric.integrator"]);
        Assert.Contains("metric=Kerr integrator=DOPRI5 tol=1E-10", pm.Banner);
        Assert.Contains("integrator=DOPRI5 tol=1E-07", off.Banner);
        Assert.False(a.StepCount.SequenceEqual(b.StepCount), "PaperMatch integrated exactly like the scene's own settings");
    }

    [Theory]
    [InlineData("metric.integrator=RK4", "Tier1_ErrorBounded", "needs an embedded error estimate")]
    [InlineData("metric.tolerance=1e-3", "Tier1_ErrorBounded", "refuses metric.tolerance")]
    [InlineData("metric.projectEvery=0", "Tier2_InvariantPreserving", "metric.projectEvery")]
    public void TiersCheckTheMetricsIntegration(string set, string tier, string expected)
    {
        var research = new ResearchModeConfig { Enabled = true, Tier = Enum.Parse<IntegratorTier>(tier), DeterministicMode = true };
        var e = Assert.Throws<UsageException>(() => HeadlessRenderer.ResolveConfig(Request([set], research)));
        Assert.Contains(expected, e.Message);
        // The same tier accepts the scene as authored (DOPRI5 at 1e-7, projection every 8 steps): the unused Tier-0 RK4 plays no part.
        HeadlessRenderer.ResolveConfig(Request([], research));
    }

    [Fact]
    public void KeysTheTransportDoesNotReadAreRefusedNamingWhatApplies()
    {
        var e = Assert.Throws<UsageException>(() => HeadlessRenderer.ResolveConfig(Request(["raymarch.integrator=Euler"])));
        Assert.Contains("raymarch.integrator does not apply", e.Message);
        Assert.Contains("metric.integrator", e.Message);
        e = Assert.Throws<UsageException>(() => HeadlessRenderer.ResolveConfig(Request(["metric.throatRadius=2"])));
        Assert.Contains("throatRadius applies only to Ellis", e.Message);
        e = Assert.Throws<UsageException>(() => HeadlessRenderer.ResolveConfig(Request(["metric.bogus=1"])));
        Assert.Contains("unknown metric key 'bogus'", e.Message);
        e = Assert.Throws<UsageException>(() => HeadlessRenderer.ResolveConfig(Request(["metric.spin=0.5"]) with { ScenePath = BundledScenes.Scene("luneburg") }));
        Assert.Contains("applies only to scenes with a \"metric\"", e.Message);
        // GRIN too: a tolerance means nothing to a fixed-step RK4 (luneburg switched to it), but applies with its own DOPRI5.
        RenderRequest lune = Request(["raymarch.tolerance=1e-9", "raymarch.integrator=RK4"]) with { ScenePath = BundledScenes.Scene("luneburg") };
        e = Assert.Throws<UsageException>(() => HeadlessRenderer.ResolveConfig(lune));
        Assert.Contains("only the adaptive integrators", e.Message);
        Assert.DoesNotContain("raymarch.tolerance", HeadlessRenderer.ResolveConfig(lune with { Overrides = ResearchOverrideParser.Parse(["raymarch.integrator=RK4"]) }).Values.Keys);
        EffectiveConfig adaptive = HeadlessRenderer.ResolveConfig(lune with { Overrides = ResearchOverrideParser.Parse(["raymarch.tolerance=1e-9"]) });
        Assert.Equal("1E-09", adaptive.Values["raymarch.tolerance"]);
    }
}
