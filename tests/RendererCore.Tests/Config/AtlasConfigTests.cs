using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Scene;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Config;

/// <summary>The atlas group (<c>--set atlas.compositing</c>, <c>atlas.passage</c>): applied, named in the banner, refused without an atlas.</summary>
public class AtlasConfigTests
{
    private static readonly SceneDescription AtlasScene = new()
    {
        Atlas = new AtlasDesc { Universes = [new SceneDescription { Name = "far" }], Wormholes = [new WormholeDesc()] },
    };

    private static EffectiveConfig Resolve(SceneDescription scene, AtlasOverrides atlas) =>
        ConfigResolver.Resolve(scene, "scenehash", new ResearchModeConfig(), new ResearchModeOverrides { Atlas = atlas });

    [Fact]
    public void CompositingOverrideReachesTheSceneAndTheBanner()
    {
        EffectiveConfig perRay = Resolve(AtlasScene, new AtlasOverrides());
        Assert.Equal(("perRay", "integrated"), (perRay.Values["atlas.compositing"], perRay.Values["atlas.passage"]));
        Assert.Contains("throats=perRay/integrated", perRay.Banner);
        EffectiveConfig film = Resolve(AtlasScene, new AtlasOverrides { Compositing = AtlasCompositing.Film });
        Assert.Equal(AtlasCompositing.Film, film.Scene.Atlas!.Compositing);
        Assert.Contains("throats=512x256-film/tabled", film.Banner);
        Assert.NotEqual(perRay.Hash, film.Hash);
        EffectiveConfig integratedFilm = Resolve(AtlasScene, new AtlasOverrides { Compositing = AtlasCompositing.Film, Passage = AtlasPassage.Integrated });
        Assert.Equal("integrated", integratedFilm.Values["atlas.passage"]);
    }

    [Fact]
    public void AtlasKeysWithoutAnAtlasAreRefused()
    {
        var e = Assert.Throws<ConfigRefusedException>(() => Resolve(new SceneDescription(), new AtlasOverrides { Compositing = AtlasCompositing.Film }));
        Assert.Contains("atlas.compositing applies only to scenes with an \"atlas\"", e.Message);
        e = Assert.Throws<ConfigRefusedException>(() => Resolve(new SceneDescription(), new AtlasOverrides { Passage = AtlasPassage.Tabled }));
        Assert.Contains("atlas.passage applies only", e.Message);
        Assert.False(Resolve(new SceneDescription(), new AtlasOverrides()).Values.ContainsKey("atlas.compositing"));
    }
}
