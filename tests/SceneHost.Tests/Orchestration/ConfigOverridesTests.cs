using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Rendering;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Orchestration;

/// <summary>compare's --a/--b keys resolve through the same effective configuration as render's --set.</summary>
public class ConfigOverridesTests
{
    // An adaptive integrator, so a tolerance applies (fixed-step methods refuse one).
    private static readonly SceneDescription Base = new() { Render = new RenderSettingsDesc { Integrator = IntegratorKind.RKF45 } };
    private static readonly SceneDescription Kerr = new() { Metric = new MetricDesc { Kind = MetricKind.Kerr, Spin = 0.5 } };

    private static EffectiveConfig Resolve(SceneDescription scene, ConfiguredRender c) => ConfigResolver.Resolve(scene, "scene", new ResearchModeConfig(), c.Overrides);

    /// <summary>For every short key: an assignment and what it must change in the resolved scene (each value differs from the default).</summary>
    private static readonly (string Key, string Value, Func<EffectiveConfig, object> Read, object Expected)[] Cases =
    [
        ("integrator", "dopri5", c => c.Scene.Render.Integrator, IntegratorKind.DOPRI5),
        ("transport", "AnalyticBend", c => c.Scene.Render.Transport, TransportMode.AnalyticBend),
        ("tolerance", "1e-8", c => c.Scene.Render.Tolerance, 1e-8),
        ("stepLength", "0.125", c => c.Scene.Render.StepLength, 0.125),
        ("minStepLength", "0.001", c => c.Scene.Render.MinStepLength, 0.001),
        ("maxStepLength", "0.25", c => c.Scene.Render.MaxStepLength, 0.25),
        ("collisionEveryNSteps", "2", c => c.Scene.Render.CollisionEveryNSteps, 2),
        ("maxSteps", "999", c => c.Scene.Render.MaxSteps, 999),
        ("escapeRadius", "75.5", c => c.Scene.Render.EscapeRadius, 75.5),
        ("fieldGrid", "true", c => c.Scene.Render.UseFieldGrid, true),
        ("fieldGridResolution", "33", c => c.Scene.Render.FieldGridResolution, 33),
        ("spp", "5", c => c.Scene.Camera.SamplesPerPixel, 5),
        ("seed", "18446744073709551615", c => c.Scene.Render.Seed, ulong.MaxValue),
        ("width", "40", c => c.Scene.Camera.Width, 40),
        ("height", "20", c => c.Scene.Camera.Height, 20),
        ("camera", "equirectangular", c => c.Scene.Camera.Model, RendererCore.Scene.CameraModelKind.Equirectangular),
    ];

    [Fact]
    public void EveryKeyIsCoveredHere() =>
        Assert.Equal(ConfigOverrides.Keys.Keys.Except(["backend", "threads"]).Order(StringComparer.Ordinal), Cases.Select(c => c.Key).Order(StringComparer.Ordinal));

    [Fact]
    public void EveryKeyAppliesAndChangesNothingElse()
    {
        ConfiguredRender plain = ConfigOverrides.Apply(Base, [], "a", 7);
        Assert.Equal((BackendMode.Core, 7, "a"), (plain.Backend, plain.Threads, plain.Label));
        Assert.Equal((BackendMode.Legacy, 3), (ConfigOverrides.Apply(Base, ["backend=Legacy", "threads=3"], "a", 7) is var s ? (s.Backend, s.Threads) : default));
        EffectiveConfig untouched = Resolve(Base, plain);
        foreach (var (key, value, read, expected) in Cases)
        {
            Assert.NotEqual(expected, read(untouched));
            EffectiveConfig c = Resolve(Base, ConfigOverrides.Apply(Base, [$" {key} = {value} "], "a", 7));
            Assert.Equal(expected, read(c));
            // Only that one setting moved: every other case still reads its default.
            foreach (var other in Cases.Where(o => o.Key != key))
                Assert.Equal(other.Read(untouched), other.Read(c));
        }
    }

    /// <summary>In a metric scene the short keys set the metric's own settings, and dotted keys are render's --set keys.</summary>
    [Fact]
    public void InAMetricSceneShortKeysSetTheMetric()
    {
        EffectiveConfig c = Resolve(Kerr, ConfigOverrides.Apply(Kerr, ["tolerance=1e-10", "integrator=RKF45", "stepLength=0.25", "maxSteps=77",
            "escapeRadius=300", "metric.spin=0.9", "softgate.enabled=false"], "a", 1));
        MetricDesc m = c.Scene.Metric!;
        Assert.Equal((1e-10, IntegratorKind.RKF45, 0.25, 77, 300.0, 0.9), (m.Tolerance, m.Integrator, m.Step, m.MaxSteps, m.EscapeRadius, m.Spin));
        Assert.Equal("false", c.Values["softgate.enabled"]);
        // A GRIN-only key in a metric scene is refused by the resolver, naming what applies.
        var e = Assert.Throws<ConfigRefusedException>(() => Resolve(Kerr, ConfigOverrides.Apply(Kerr, ["minStepLength=0.01"], "a", 1)));
        Assert.Contains("raymarch.dtMin does not apply", e.Message);
        Assert.Contains("metric.tolerance", e.Message);
    }

    public static IEnumerable<object[]> BadValues() =>
    [
        ["backend", "cuda"], ["threads", "0"], ["threads", "two"], ["integrator", "RK5"], ["integrator", "99"],
        ["transport", "1"], ["transport", "Teleport"], ["tolerance", "-1"], ["tolerance", "NaN"], ["stepLength", "0"],
        ["minStepLength", "x"], ["maxStepLength", "Infinity"], ["collisionEveryNSteps", "-2"], ["maxSteps", "1.5"],
        ["escapeRadius", ""], ["fieldGrid", "yes"], ["fieldGridResolution", "0"], ["spp", "0"], ["seed", "-1"],
        ["width", "x"], ["height", "0"],
    ];

    /// <summary>Bad values are refused while parsing, with the key (in its --set spelling where the short key maps onto one).</summary>
    [Theory]
    [MemberData(nameof(BadValues))]
    public void BadValuesAreUsageErrorsNamingTheKey(string key, string value)
    {
        var e = Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, [$"{key}={value}"], "a", 1));
        string canonical = key switch
        {
            "minStepLength" => "dtMin", "maxStepLength" => "dtMax", "maxSteps" => "maxStepsPerRay",
            "spp" or "seed" or "width" or "height" => "film." + key, _ => key,
        };
        Assert.Contains(canonical, e.Message);
    }

    [Fact]
    public void UnknownKeysMalformedItemsAndInconsistentSettingsAreRefused()
    {
        Assert.Contains("'colour'", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["colour=red"], "b", 1)).Message);
        Assert.Contains("--b", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["spp"], "b", 1)).Message);
        Assert.Contains("KEY=VALUE", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["=4"], "a", 1)).Message);
        Assert.Contains("dtMin", Assert.Throws<ConfigRefusedException>(() =>
            Resolve(Base, ConfigOverrides.Apply(Base, ["minStepLength=0.3", "maxStepLength=0.2"], "a", 1))).Message);
        Assert.Contains("16384", Assert.Throws<ConfigRefusedException>(() => Resolve(Base, ConfigOverrides.Apply(Base, ["width=99999"], "a", 1))).Message);
    }
}
