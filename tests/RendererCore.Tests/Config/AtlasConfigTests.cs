using XPrimeRay.RendererCore.Common;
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
        EffectiveConfig perRay = Resolve(AtlasScene, new AtlasOverrides { Passage = AtlasPassage.Integrated });
        Assert.Equal(("perRay", "integrated"), (perRay.Values["atlas.compositing"], perRay.Values["atlas.passage"]));
        Assert.Contains("throats=perRay/integrated", perRay.Banner);
        EffectiveConfig film = Resolve(AtlasScene, new AtlasOverrides { Compositing = AtlasCompositing.Film });
        Assert.Equal(AtlasCompositing.Film, film.Scene.Atlas!.Compositing);
        Assert.Contains("throats=512x256-film/tabled", film.Banner);
        Assert.NotEqual(perRay.Hash, film.Hash);
        EffectiveConfig integratedFilm = Resolve(AtlasScene, new AtlasOverrides { Compositing = AtlasCompositing.Film, Passage = AtlasPassage.Integrated });
        Assert.Equal("integrated", integratedFilm.Values["atlas.passage"]);
    }

    /// <summary>
    /// Unset, the passage is tabled unless an object reaches into a mouth's ball (radius ρ + w/2 = 1.5 here, at the origin)
    /// and curved-hit refinement is off; with it on (the default) the tabled path is re-integrated there instead.
    /// </summary>
    [Fact]
    public void UnsetPassageIsChosenFromTheGeometryAndNamed()
    {
        EffectiveConfig empty = Resolve(AtlasScene, new AtlasOverrides());
        Assert.Equal("tabled (auto: no object reaches into a mouth's ball)", empty.Values["atlas.passage"]);
        Assert.Equal(AtlasPassage.Tabled, empty.Scene.Atlas!.Passage);
        Assert.Contains("throats=perRay/tabled ", empty.Banner);
        // A unit sphere 2.4 from the mouth's centre reaches 1.4 < 1.5 from it; at 2.6 it stays out.
        SceneDescription Near(double x) => AtlasScene with
        {
            Primitives = [new PrimitiveDesc { Path = "ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.Translation(new Double3(x, 0, 0)) }],
        };
        EffectiveConfig inside = Resolve(Near(2.4), new AtlasOverrides());
        Assert.Equal("tabled (auto: ball reaches into a mouth's ball, whose tabled path is re-integrated where it can touch a surface)", inside.Values["atlas.passage"]);
        Assert.Equal(AtlasPassage.Tabled, inside.Scene.Atlas!.Passage);
        EffectiveConfig unrefined = Resolve(Near(2.4) with { Render = new RenderSettingsDesc { RefineRelativeTolerance = 0 } }, new AtlasOverrides());
        Assert.Equal("integrated (auto: ball reaches into a mouth's ball and curved-hit refinement is off)", unrefined.Values["atlas.passage"]);
        Assert.Equal(AtlasPassage.Integrated, unrefined.Scene.Atlas!.Passage);
        Assert.StartsWith("tabled", Resolve(Near(2.6), new AtlasOverrides()).Values["atlas.passage"]);
        // A floor plane 1.6 below the centre stays out; 1.4 below it reaches in.
        SceneDescription Floor(double y) => AtlasScene with
        {
            Primitives = [new PrimitiveDesc { Path = "floor", Kind = PrimitiveKind.Plane, WorldFromLocal = Affine3.Translation(new Double3(0, -y, 0)) }],
        };
        Assert.StartsWith("tabled", Resolve(Floor(1.6), new AtlasOverrides()).Values["atlas.passage"]);
        Assert.Contains("floor reaches into a mouth's ball, whose tabled path", Resolve(Floor(1.4), new AtlasOverrides()).Values["atlas.passage"]);
        Assert.StartsWith("integrated", Resolve(Floor(1.4) with { Render = new RenderSettingsDesc { RefinePixelBudget = 0 } }, new AtlasOverrides()).Values["atlas.passage"]);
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
