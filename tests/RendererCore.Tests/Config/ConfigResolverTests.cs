using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Config;

public class ConfigResolverTests
{
    private static readonly SceneDescription Scene = new()
    {
        Render = new RenderSettingsDesc { Integrator = IntegratorKind.DOPRI5, Tolerance = 1e-7 },
    };

    private static EffectiveConfig Resolve(ResearchModeConfig? research = null, ResearchModeOverrides? overrides = null, ResearchModeOverrides? cli = null) =>
        ConfigResolver.Resolve(Scene, "scenehash", research ?? new ResearchModeConfig(), overrides, cli);

    [Fact]
    public void HashIsStableAndIndependentOfKeyOrder()
    {
        EffectiveConfig a = Resolve(), b = Resolve();
        Assert.Equal(a.Hash, b.Hash);
        // The same values inserted in reverse order hash identically: the canonical text sorts keys ordinally.
        var reversed = new Dictionary<string, string>();
        foreach (var kv in a.Values.Reverse()) reversed[kv.Key] = kv.Value;
        Assert.Equal(a.Hash, EffectiveConfig.ComputeHash(reversed));
        Assert.Matches("^[0-9a-f]{16}$", a.Hash);
    }

    public static IEnumerable<object[]> EachGroup() =>
    [
        [new ResearchModeOverrides { Film = new FilmOverrides { Seed = 9 } }],
        [new ResearchModeOverrides { Broadphase = new BroadphaseOverrides { MaxSegmentsPerRay = 77 } }],
        [new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Tolerance = 1e-9 } }],
        [new ResearchModeOverrides { RayMarch = new RayMarchOverrides { TransportModel = TransportModel.GordonGeodesic } }],
        [new ResearchModeOverrides { SoftGate = new SoftGateOverrides { Enabled = false } }],
        [new ResearchModeOverrides { SoftGate = new SoftGateOverrides { MaxProbesPerPixel = 3 } }],
        [new ResearchModeOverrides { Budget = new BudgetOverrides { RowsPerBand = 3 } }],
        [new ResearchModeOverrides { Debug = new DebugOverrides { StrictInvariants = true } }],
    ];

    [Theory]
    [MemberData(nameof(EachGroup))]
    public void EveryOverrideGroupChangesTheHash(ResearchModeOverrides overrides)
    {
        Assert.NotEqual(Resolve().Hash, Resolve(overrides: overrides).Hash);
    }

    [Fact]
    public void SceneContentAndPresetChangeTheHashButThreadsCannot()
    {
        string baseline = Resolve().Hash;
        Assert.NotEqual(baseline, ConfigResolver.Resolve(Scene, "otherscene", new ResearchModeConfig()).Hash);
        Assert.NotEqual(baseline, Resolve(new ResearchModeConfig { Enabled = true, Preset = ResearchPreset.Validate }).Hash);
        // Thread count is not an input of the resolver at all: results do not depend on it (tested on films elsewhere).
        Assert.DoesNotContain(Resolve().Values.Keys, k => k.Contains("thread"));
    }

    [Fact]
    public void PrecedenceIsSceneThenPresetThenOverridesThenFlags()
    {
        var research = new ResearchModeConfig { Enabled = true, Preset = ResearchPreset.Validate };
        // Scene says 1e-7; Validate tightens to 1e-8; overrides say 1e-9; the CLI says 1e-10.
        Assert.Equal(1e-7, Resolve().Scene.Render.Tolerance);
        Assert.Equal(1e-8, Resolve(research).Scene.Render.Tolerance);
        var overrides = new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Tolerance = 1e-9 }, Film = new FilmOverrides { Width = 100 } };
        Assert.Equal(1e-9, Resolve(research, overrides).Scene.Render.Tolerance);
        var cli = new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Tolerance = 1e-10 } };
        EffectiveConfig all = Resolve(research, overrides, cli);
        Assert.Equal(1e-10, all.Scene.Render.Tolerance);
        // A layer replaces only what it sets: the override's width survives the CLI layer.
        Assert.Equal(100, all.Scene.Camera.Width);
        Assert.Equal("1E-10", all.Values["raymarch.tolerance"]);
    }

    [Fact]
    public void SoftGateDrivesTheRefinementBudget()
    {
        Assert.Equal(64, Resolve().Scene.Render.RefinePixelBudget);
        Assert.Equal(3, Resolve(overrides: new ResearchModeOverrides { SoftGate = new SoftGateOverrides { MaxProbesPerPixel = 3 } }).Scene.Render.RefinePixelBudget);
        Assert.Equal(0, Resolve(overrides: new ResearchModeOverrides { SoftGate = new SoftGateOverrides { Enabled = false } }).Scene.Render.RefinePixelBudget);
    }

    /// <summary>film.footprints replaces the scene's render.footprints and is echoed; unset, the echo says what each backend does.</summary>
    [Fact]
    public void FootprintsOverrideReachesTheSceneAndTheEcho()
    {
        var off = Resolve(overrides: new ResearchModeOverrides { Film = new FilmOverrides { Footprints = false } });
        Assert.False(off.Scene.Render.Footprints);
        Assert.Equal("false", off.Values["film.footprints"]);
        Assert.StartsWith("default", Resolve().Values["film.footprints"]);
        Assert.NotEqual(off.Hash, Resolve().Hash);
    }

    /// <summary>The charter's random probe chance was parsed and hashed but read by nothing; it is not a key any more.</summary>
    [Fact]
    public void NoSoftGateKeyIsEchoedThatNothingReads()
    {
        var values = Resolve().Values;
        Assert.DoesNotContain("softgate.randomProbeChance", values.Keys);
        Assert.Contains("softgate.maxProbesPerPixel", values.Keys);
    }

    [Fact]
    public void TiersRefuseSettingsThatBreakTheirPromise()
    {
        var tier1 = new ResearchModeConfig { Enabled = true, Tier = IntegratorTier.Tier1_ErrorBounded };
        var rk4 = new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Integrator = IntegratorKind.RK4 } };
        Assert.Contains("embedded error estimate", Assert.Throws<ConfigRefusedException>(() => Resolve(tier1, rk4)).Message);
        var loose = new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Tolerance = 1e-2 } };
        Assert.Contains("tolerance", Assert.Throws<ConfigRefusedException>(() => Resolve(tier1, loose)).Message);
        var budget = new ResearchModeOverrides { Budget = new BudgetOverrides { TimeBudgetSeconds = 1 } };
        Assert.Contains("time budget", Assert.Throws<ConfigRefusedException>(() => Resolve(tier1, budget)).Message);

        var tier2 = new ResearchModeConfig { Enabled = true, Tier = IntegratorTier.Tier2_InvariantPreserving };
        Assert.Contains("DeterministicMode", Assert.Throws<ConfigRefusedException>(() => Resolve(tier2)).Message);
        var tier2Det = tier2 with { DeterministicMode = true };
        Assert.Contains("constraint", Assert.Throws<ConfigRefusedException>(() => Resolve(tier2Det)).Message);
        var projected = new ResearchModeOverrides { RayMarch = new RayMarchOverrides { ConstraintProjection = true } };
        Assert.True(Resolve(tier2Det, projected).ConstraintProjection);
        var verlet = new ResearchModeOverrides { RayMarch = new RayMarchOverrides { Integrator = IntegratorKind.Verlet } };
        Assert.Equal(IntegratorTier.Tier2_InvariantPreserving, Resolve(tier2Det, verlet).Tier);

        var bend = SceneWith(TransportMode.AnalyticBend);
        Assert.Contains("AnalyticBend", Assert.Throws<ConfigRefusedException>(() => ConfigResolver.Resolve(bend, "h", tier1)).Message);
    }

    private static SceneDescription SceneWith(TransportMode mode) => Scene with { Render = Scene.Render with { Transport = mode } };

    [Fact]
    public void PresetsSetTheirTierAndDeterminism()
    {
        EffectiveConfig paper = Resolve(new ResearchModeConfig { Enabled = true, Preset = ResearchPreset.PaperMatch });
        Assert.Equal(IntegratorTier.Tier2_InvariantPreserving, paper.Tier);
        Assert.True(paper.DeterministicMode);
        Assert.True(paper.ConstraintProjection);
        Assert.True(paper.Scene.Render.ConstraintProjection);
        Assert.Equal(1e-10, paper.Scene.Render.Tolerance);
        Assert.Contains(paper.Hash, paper.Banner);
    }
}
