using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using XPrimeRay.SceneHost.Tracing;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>The scene file's "atlas": universes as scene files, wormholes with a mouth in each of two, and its errors.</summary>
public class AtlasReaderTests
{
    private const string Far = "{ \"format\": \"xprimeray-scene/1\", \"name\": \"far\", \"background\": { \"type\": \"solid\", \"color\": [0, 0, 1] } }";

    private static string Root(string atlasBody) => Header + "\"atlas\": { " + atlasBody + " } }";

    [Fact]
    public void BundledSceneLoadsItsThreeUniversesAndTwoWormholes()
    {
        SceneDescription s = SceneLoading.Load(BundledScenes.Scene("wormhole-atlas"));
        AtlasDesc atlas = Assert.IsType<AtlasDesc>(s.Atlas);
        Assert.Equal(3, atlas.UniverseCount);
        Assert.Equal(["atlas-dunes", "atlas-ice"], atlas.Universes.Select(u => u.Name));
        Assert.Equal(2, atlas.Wormholes.Count);
        Assert.Equal((1, 2), (atlas.Wormholes[1].A.Universe, atlas.Wormholes[1].B.Universe));
        Assert.Equal(1.6, atlas.Wormholes[1].A.Scale);
        Assert.Equal(8, atlas.CrossingBudget);
    }

    [Fact]
    public void CompositingPassageAndFilmSizeAreRead()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("far.json"), Far);
        AtlasDesc atlas = Load(Root("\"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ], \"compositing\": \"film\", \"filmSize\": [64, 32]"),
            baseDirectory: dir.Path).Atlas!;
        Assert.Equal((AtlasCompositing.Film, 64, 32), (atlas.Compositing, atlas.FilmWidth, atlas.FilmHeight));
        // Film compositing tables its passages unless told otherwise; per-ray continuation integrates them.
        Assert.Equal(AtlasPassage.Tabled, atlas.EffectivePassage);
        AtlasDesc perRay = Load(Root("\"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ], \"passage\": \"tabled\""), baseDirectory: dir.Path).Atlas!;
        Assert.Equal((AtlasCompositing.PerRay, AtlasPassage.Tabled), (perRay.Compositing, perRay.EffectivePassage));
        Assert.Equal(AtlasPassage.Integrated, Load(Root("\"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ]"), baseDirectory: dir.Path).Atlas!.EffectivePassage);
    }

    [Fact]
    public void FilmSizeWithoutFilmCompositingIsAnError()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("far.json"), Far);
        ExpectSingleError(Root("\"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ], \"filmSize\": §[64, 32]"),
            "$.atlas.filmSize", "only \"compositing\": \"film\" renders", baseDirectory: dir.Path);
        ExpectSingleError(Root("\"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ], \"compositing\": §\"flim\""),
            "$.atlas.compositing", "unknown compositing mode 'flim'", baseDirectory: dir.Path);
    }

    [Fact]
    public void MissingUniverseFileIsAnErrorAtItsName()
    {
        using var dir = new TempDirectory();
        ExpectSingleError(Header + "\"atlas\": { \"universes\": [§\"nowhere.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ] } }",
            "$.atlas.universes[0]", "does not exist", baseDirectory: dir.Path);
    }

    [Fact]
    public void MouthInAUniverseThatDoesNotExistIsAnError()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("far.json"), Far);
        ExpectSingleError(Root("\"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": { \"universe\": §2 } } ]"),
            "$.atlas.wormholes[0].b.universe", "universe 2 does not exist", baseDirectory: dir.Path);
    }

    [Fact]
    public void AUniverseMayNotDeclareUniversesOfItsOwn()
    {
        // This also keeps files from including each other in a loop: a universe's own atlas is never followed.
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("loop.json"), Root("\"universes\": [\"loop.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ]"));
        SceneFileException e = Fail(Root("\"universes\": [\"loop.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ]"), baseDirectory: dir.Path);
        Assert.Contains("declares an atlas of its own", e.Message);
    }

    [Fact]
    public void AnAtlasWithAMetricOrFieldsIsAnError()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("far.json"), Far);
        SceneFileException metric = Fail(Header + "\"metric\": { \"type\": \"Ellis\" }, \"atlas\": { \"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ] } }", baseDirectory: dir.Path);
        Assert.Contains("cannot also have a \"metric\"", metric.Message);
        SceneFileException fields = Fail(Header + "\"fields\": [ { \"rOuter\": 1 } ], \"atlas\": { \"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ] } }", baseDirectory: dir.Path);
        Assert.Contains("cannot have \"fields\"", fields.Message);
    }

    [Fact]
    public void SettingsThatDoNotApplyToAnAtlasAreErrors()
    {
        using var dir = new TempDirectory();
        File.WriteAllText(dir.File("far.json"), Far);
        ExpectSingleError(Header + "\"render\": { §\"integrator\": \"RK4\" }, \"atlas\": { \"universes\": [\"far.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ] } }",
            "$.render.integrator", "does not apply to a scene with an \"atlas\"", baseDirectory: dir.Path);
        File.WriteAllText(dir.File("cam.json"), "{ \"format\": \"xprimeray-scene/1\", \"camera\": { \"fovY\": 30 } }");
        SceneFileException e = Fail(Root("\"universes\": [\"cam.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ]"), baseDirectory: dir.Path);
        Assert.Contains("has a \"camera\"", e.Message);
        File.WriteAllText(dir.File("lamp.json"), "{ \"format\": \"xprimeray-scene/1\", \"light\": { \"points\": [ { \"position\": [0, 3, 0] } ] } }");
        SceneFileException lamp = Fail(Root("\"universes\": [\"lamp.json\"], \"wormholes\": [ { \"a\": {}, \"b\": {} } ]"), baseDirectory: dir.Path);
        Assert.Contains("has point lights", lamp.Message);
        Assert.Contains("directional light", lamp.Message);
    }

    [Fact]
    public void AnAtlasNeedsAWormhole()
    {
        ExpectSingleError(Root("\"wormholes\": §[]"), "$.atlas.wormholes", "at least one wormhole");
    }

    [Fact]
    public void TraceThroughTheBundledSceneReportsItsCrossing()
    {
        // Aimed at mouth A's centre from the camera: radial, so it passes the throat and leaves mouth B (turned half round
        // about y in universe 1) along the mirrored direction; the throat points lie ρ = 1 from both centres.
        TraceReport r = SingleRayTracer.Trace(new TraceRequest
        {
            ScenePath = BundledScenes.Scene("wormhole-atlas"),
            From = new(0.4, 2.0, 3.9),
            Direction = new(-0.4, -0.1, -3.9),
        });
        AtlasTraceInfo atlas = Assert.IsType<AtlasTraceInfo>(r.Atlas);
        var c = Assert.Single(atlas.Crossings);
        Assert.Equal((0, 0, 1), (atlas.StartUniverse, c.FromUniverse, c.ToUniverse));
        Assert.Equal(1.0, (c.FromPoint - new RendererCore.Common.Double3(0, 1.9, 0)).Length(), 9);
        Assert.Equal(1.0, (c.ToPoint - new RendererCore.Common.Double3(0, 1.9, 0)).Length(), 9);
        Assert.Equal(1, atlas.FinalUniverse);
    }
}
