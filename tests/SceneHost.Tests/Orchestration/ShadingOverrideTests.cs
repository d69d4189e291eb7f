using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Rendering;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Orchestration;

/// <summary>--set shading.* reaches the resolved scene, and is refused where the scene does not read it.</summary>
public class ShadingOverrideTests
{
    private static readonly SceneDescription Lit = new()
    {
        Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere }],
        Light = new LightDesc { Points = [new PointLightDesc { Position = new Double3(0, 3, 0), Intensity = 2 }] },
    };

    private static EffectiveConfig Resolve(SceneDescription scene, params string[] set) =>
        ConfigResolver.Resolve(scene, "scene", new ResearchModeConfig(), ResearchOverrideParser.Parse(set));

    [Fact]
    public void EveryShadingKeyReachesTheResolvedScene()
    {
        EffectiveConfig c = Resolve(Lit, "shading.shadows=false", "shading.maxPathDepth=3", "shading.lightIntensity=0.25",
            "shading.ambient=0.5", "shading.pointLightScale=4");
        Assert.False(c.Scene.Render.Shadows);
        Assert.Equal(3, c.Scene.Render.MaxPathDepth);
        Assert.Equal(0.25, c.Scene.Light.Intensity);
        Assert.Equal(0.5, c.Scene.Light.Ambient);
        Assert.Equal(8, c.Scene.Light.Points[0].Intensity);
        Assert.Equal(("false", "3", "0.25", "0.5", "8"), (c.Values["shading.shadows"], c.Values["shading.maxPathDepth"],
            c.Values["shading.lightIntensity"], c.Values["shading.ambient"], c.Values["shading.pointLights"]));
        // Nothing set: the scene's own values.
        EffectiveConfig plain = Resolve(Lit);
        Assert.Equal((true, 8, 1.0, 0.15, 2.0), (plain.Scene.Render.Shadows, plain.Scene.Render.MaxPathDepth, plain.Scene.Light.Intensity,
            plain.Scene.Light.Ambient, plain.Scene.Light.Points[0].Intensity));
    }

    [Theory]
    [InlineData("shading.shadows=false", "shading.shadows does not apply")]
    [InlineData("shading.maxPathDepth=4", "shading.maxPathDepth does not apply")]
    public void SpawnedRayKeysAreRefusedInAMetricScene(string set, string message)
    {
        var kerr = Lit with { Light = new LightDesc(), Metric = new MetricDesc { Kind = MetricKind.Kerr, Spin = 0.5 } };
        var e = Assert.Throws<ConfigRefusedException>(() => Resolve(kerr, set));
        Assert.Contains(message, e.Message);
        Assert.Contains("Kerr metric", e.Message);
    }

    [Fact]
    public void LightKeysAreRefusedWithoutSurfacesOrPointLights()
    {
        Assert.Contains("no objects", Assert.Throws<ConfigRefusedException>(() => Resolve(new SceneDescription(), "shading.ambient=0.3")).Message);
        Assert.Contains("no point lights", Assert.Throws<ConfigRefusedException>(() =>
            Resolve(Lit with { Light = new LightDesc() }, "shading.pointLightScale=2")).Message);
    }

    [Theory]
    [InlineData("shading.ambience=1", "unknown key 'shading.ambience'")]
    [InlineData("shading.ambient=-1", "shading.ambient must be a number ≥ 0")]
    [InlineData("shading.maxPathDepth=0", "shading.maxPathDepth must be at least 1")]
    [InlineData("shading.shadows=maybe", "'maybe' is not a valid value for shading.shadows")]
    public void BadValuesAreUsageErrors(string set, string message) =>
        Assert.Contains(message, Assert.Throws<UsageException>(() => ResearchOverrideParser.Parse([set])).Message);

    [Fact]
    public void TooDeepAPathIsRefused() =>
        Assert.Contains("from 1 to 64", Assert.Throws<ConfigRefusedException>(() => Resolve(Lit, "shading.maxPathDepth=65")).Message);
}
