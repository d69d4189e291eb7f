using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Rendering;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Rendering;

/// <summary>--quality sets its documented values, only where they apply, and stays under --set and the flags.</summary>
public class RenderQualityTests
{
    private static EffectiveConfig Resolve(SceneDescription s, RenderQuality q, int? spp = null, ResearchModeOverrides? set = null) =>
        ConfigResolver.Resolve(s, "h", new ResearchModeConfig(), set,
            new ResearchModeOverrides { Film = new FilmOverrides { SamplesPerPixel = spp } }, RenderQualityPresets.For(s, q, spp));

    private static readonly SceneDescription Dopri = new()
    {
        Camera = new CameraDesc { SamplesPerPixel = 9, Adaptive = new AdaptiveSampling(4, 0.1) },
        Render = new RenderSettingsDesc { Integrator = IntegratorKind.DOPRI5, Tolerance = 1e-6 },
    };

    [Fact]
    public void DraftIsOneCentreSampleWithTheScenesIntegration()
    {
        CameraDesc c = Resolve(Dopri, RenderQuality.Draft).Scene.Camera;
        Assert.Equal((1, PixelFilter.Box, false), (c.SamplesPerPixel, c.Filter, c.Adaptive.Enabled));
        Assert.Equal(1e-6, Resolve(Dopri, RenderQuality.Draft).Scene.Render.Tolerance);
    }

    [Fact]
    public void FinalSamplesAdaptivelyFiltersAndTightensOnlyWhatApplies()
    {
        EffectiveConfig f = Resolve(Dopri, RenderQuality.Final);
        Assert.Equal(RenderQualityPresets.FinalSamples, f.Scene.Camera.SamplesPerPixel);
        Assert.Equal(FilterKind.Gaussian, f.Scene.Camera.Filter.Kind);
        Assert.Equal(new AdaptiveSampling(RenderQualityPresets.FinalMinSamples, RenderQualityPresets.FinalNoiseTarget), f.Scene.Camera.Adaptive);
        Assert.Equal(RenderQualityPresets.FinalGrinTolerance, f.Scene.Render.Tolerance);
        // A fixed-step scene has no tolerance to tighten, and a scene already tighter keeps its own.
        Assert.Equal(new RenderSettingsDesc().Tolerance, Resolve(new SceneDescription(), RenderQuality.Final).Scene.Render.Tolerance);
        SceneDescription tight = Dopri with { Render = Dopri.Render with { Tolerance = 1e-11 } };
        Assert.Equal(1e-11, Resolve(tight, RenderQuality.Final).Scene.Render.Tolerance);
        // A metric scene: the metric's own tolerance.
        SceneDescription kerr = new() { Metric = new MetricDesc { Kind = MetricKind.Kerr, Spin = 0.5, Tolerance = 1e-7 } };
        Assert.Equal(RenderQualityPresets.FinalMetricTolerance, Resolve(kerr, RenderQuality.Final).Scene.Metric!.Tolerance);
    }

    [Fact]
    public void AdaptiveSamplingOnTheLegacyBackendIsAUsageError()
    {
        EffectiveConfig f = Resolve(Dopri with { Camera = Dopri.Camera with { Width = 8, Height = 4 } }, RenderQuality.Final);
        var e = Assert.Throws<UsageException>(() => HeadlessRenderer.RenderFilm(f, RendererCore.RenderBackends.BackendMode.Legacy, 1, null, new RendererCore.Telemetry.RenderStats()));
        Assert.Contains("needs the core backend", e.Message);
    }

    [Fact]
    public void FlagsAndSetStillOverrideFinal()
    {
        EffectiveConfig f = Resolve(Dopri, RenderQuality.Final, spp: 4, set: new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Tolerance = 1e-5 } });
        Assert.Equal(4, f.Scene.Camera.SamplesPerPixel);
        Assert.Equal(4, f.Scene.Camera.Adaptive.MinSamples); // the minimum follows a lower --spp cap
        Assert.Equal(1e-5, f.Scene.Render.Tolerance);
    }
}
