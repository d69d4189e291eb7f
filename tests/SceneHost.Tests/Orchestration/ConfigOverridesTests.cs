using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Rendering;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Orchestration;

public class ConfigOverridesTests
{
    private static readonly SceneDescription Base = new();

    /// <summary>For every key: an assignment and what it must change (each value differs from the default).</summary>
    private static readonly (string Key, string Value, Func<ConfiguredRender, object> Read, object Expected)[] Cases =
    [
        ("backend", "Legacy", c => c.Backend, BackendMode.Legacy),
        ("threads", "3", c => c.Threads, 3),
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
    ];

    [Fact]
    public void EveryKeyIsCoveredHere() =>
        Assert.Equal(ConfigOverrides.Keys.Keys.OrderBy(k => k, StringComparer.Ordinal), Cases.Select(c => c.Key).OrderBy(k => k, StringComparer.Ordinal));

    [Fact]
    public void EveryKeyAppliesAndChangesNothingElse()
    {
        ConfiguredRender untouched = ConfigOverrides.Apply(Base, [], "a", 7);
        Assert.Equal((BackendMode.Core, 7, "a"), (untouched.Backend, untouched.Threads, untouched.Label));
        Assert.Equal(Base, untouched.Scene);
        foreach (var (key, value, read, expected) in Cases)
        {
            Assert.NotEqual(expected, read(untouched));
            ConfiguredRender c = ConfigOverrides.Apply(Base, [$" {key} = {value} "], "a", 7);
            Assert.Equal(expected, read(c));
            // Only that one setting moved: every other case still reads its default.
            foreach (var other in Cases.Where(o => o.Key != key))
                Assert.Equal(other.Read(untouched), other.Read(c));
        }
        ConfiguredRender all = ConfigOverrides.Apply(Base, Cases.Select(c => $"{c.Key}={c.Value}"), "b", 7);
        Assert.All(Cases, c => Assert.Equal(c.Expected, c.Read(all)));
    }

    public static IEnumerable<object[]> BadValues() =>
    [
        ["backend", "gpu"], ["threads", "0"], ["threads", "two"], ["integrator", "RK5"], ["integrator", "99"],
        ["transport", "1"], ["transport", "Teleport"], ["tolerance", "-1"], ["tolerance", "NaN"], ["stepLength", "0"],
        ["minStepLength", "x"], ["maxStepLength", "Infinity"], ["collisionEveryNSteps", "-2"], ["maxSteps", "1.5"],
        ["escapeRadius", ""], ["fieldGrid", "yes"], ["fieldGridResolution", "0"], ["spp", "0"], ["seed", "-1"],
        ["width", "99999999999"], ["height", "0"],
    ];

    [Theory]
    [MemberData(nameof(BadValues))]
    public void BadValuesAreUsageErrorsNamingTheKey(string key, string value)
    {
        var e = Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, [$"{key}={value}"], "a", 1));
        Assert.Contains(key, e.Message);
    }

    [Fact]
    public void UnknownKeysAndMalformedItemsAreUsageErrors()
    {
        Assert.Contains("'colour'", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["colour=red"], "b", 1)).Message);
        Assert.Contains("--b", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["spp"], "b", 1)).Message);
        Assert.Contains("KEY=VALUE", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["=4"], "a", 1)).Message);
        Assert.Contains("minStepLength", Assert.Throws<UsageException>(() => ConfigOverrides.Apply(Base, ["minStepLength=0.3", "maxStepLength=0.2"], "a", 1)).Message);
    }
}
