using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>
/// The scene reader refuses a "metric" key that does not apply to the metric's type (or to its observer kind or disk
/// coloring), at the key, naming the type and the keys that do apply; and reads every key that applies through the
/// parameter declarations.
/// </summary>
public class MetricReaderApplicabilityTests
{
    [Theory]
    [InlineData("{ \"type\": \"Ellis\", §\"spin\": 0.5 }", "$.metric.spin", "spin applies only to Kerr and KerrBL metrics, not to Ellis",
        "Ellis takes: type, throatRadius, integrator, tolerance, step, maxSteps, escapeRadius, maxStepFraction, projectEvery, observer, redshift, disk, placement, farBackground")]
    [InlineData("{ \"type\": \"Schwarzschild\", §\"throatRadius\": 2 }", "$.metric.throatRadius", "throatRadius applies only to Ellis metrics, not to Schwarzschild",
        "Schwarzschild takes: type, mass, integrator")]
    [InlineData("{ \"type\": \"Ellis\", §\"horizonMargin\": 0.1 }", "$.metric.horizonMargin",
        "horizonMargin applies only to Schwarzschild, Kerr, KerrBL and Expression metrics, not to Ellis", "remove it")]
    [InlineData("{ \"type\": \"Ellis\", §\"mass\": -1 }", "$.metric.mass", "mass applies only to Schwarzschild, Kerr and KerrBL metrics", "")]
    [InlineData("{ \"type\": \"Kerr\", \"observer\": { §\"orbitRadius\": 12 } }", "$.metric.observer.orbitRadius",
        "orbitRadius applies only when kind is circular, not static", "set kind to circular")]
    [InlineData("{ \"type\": \"Kerr\", \"observer\": { \"kind\": \"Zamo\", §\"orbitRadius\": 12 } }", "$.metric.observer.orbitRadius",
        "orbitRadius applies only when kind is circular, not zamo", "")]
    [InlineData("{ \"type\": \"Kerr\", \"observer\": { \"kind\": §\"orbiting\", \"orbitRadius\": 12 } }", "$.metric.observer.kind",
        "unknown observer kind 'orbiting'", "allowed values: static, zamo, circular")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { \"coloring\": \"Radius\", §\"temperature\": 5000 } }", "$.metric.disk.temperature",
        "temperature applies only when coloring is Blackbody, not Radius", "")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { §\"outerColor\": [1, 0, 0] } }", "$.metric.disk.outerColor",
        "outerColor applies only when coloring is Radius, not Blackbody", "set coloring to Radius")]
    [InlineData("{ \"type\": \"Kerr\", §\"farBackground\": { \"type\": \"solid\" } }", "$.metric.farBackground",
        "farBackground applies only to the wormholes (Ellis and Interstellar), not to Kerr", "remove it")]
    [InlineData("{ \"type\": \"Kerr\", \"redshift\": §1 }", "$.metric.redshift", "expected true or false", "")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { \"coloring\": \"Radius\", \"innerColor\": §[1, 0] } }", "$.metric.disk.innerColor",
        "innerColor needs exactly 3 numbers", "")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { §\"time\": 40 } }", "$.metric.disk.time",
        "time applies only when pattern is Spiral or Spots, not None", "")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { \"pattern\": \"Spots\", §\"patternPitch\": 30 } }", "$.metric.disk.patternPitch",
        "patternPitch applies only when pattern is Spiral, not Spots", "")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { \"pattern\": \"Spiral\", \"patternContrast\": §1.5 } }", "$.metric.disk.patternContrast",
        "patternContrast (1.5) of spiral arms must be at most 1", "use a value in 0..1")]
    [InlineData("{ \"type\": \"Kerr\", \"disk\": { \"pattern\": \"Spiral\", \"patternPitch\": §120 } }", "$.metric.disk.patternPitch",
        "patternPitch (120) must be at most 90 degrees", "")]
    public void KeyThatDoesNotApplyIsOneErrorAtTheKey(string metric, string jsonPath, string problem, string fix)
    {
        SceneFileError error = ExpectSingleError(Header + "\"metric\": " + metric + " }", jsonPath, problem);
        Assert.Contains(fix, error.Fix);
    }

    public static IEnumerable<object[]> KindsAndKeys() =>
        from kind in Enum.GetValues<MetricKind>()
        from p in MetricParameterTable.All
        select new object[] { kind, p.Key };

    /// <summary>
    /// Every key of the declarations under every metric type: one that applies is read (its value comes back from the
    /// loaded metric), one that does not is the single error at that key. Each key carries a valid value other than its
    /// default, with what it depends on (the observer kind or disk coloring it needs, an Expression's formulas).
    /// </summary>
    [Theory]
    [MemberData(nameof(KindsAndKeys))]
    public void EveryKeyIsReadWhereItAppliesAndRefusedElsewhere(MetricKind kind, string key)
    {
        MetricParameter p = MetricParameterTable.Find(key)!;
        (MetricValue value, string written) = Sample(p);
        var top = new List<string> { $"\"type\": \"{kind}\"" };
        var nested = new Dictionary<string, List<string>>();
        void Put(MetricParameter q, string json)
        {
            if (q.Group is null) top.Add($"\"{q.Leaf}\": {json}");
            else (nested.TryGetValue(q.Group.Key, out var list) ? list : nested[q.Group.Key] = []).Add($"\"{q.Leaf}\": {json}");
        }
        if (p.Condition is { } c) Put(c.Choice, $"\"{c.Values[0]}\"");
        if (kind == MetricKind.Expression && p != ExpressionParameters.Components) top.Add("\"components\": [\"-1\", 0, 0, 0, 1, 0, 0, 1, 0, 1]");
        Put(p, "§" + written);
        top.AddRange(nested.Select(n => $"\"{n.Key}\": {{ {string.Join(", ", n.Value)} }}"));
        string text = Header + "\"metric\": { " + string.Join(", ", top) + " } }";

        if (MetricParameterTable.For(kind).Contains(p))
        {
            MetricDesc m = Load(Unmark(text).Json).Metric!;
            Assert.Equal(p.Format(value), p.Format(p.Get(m)));
            return;
        }
        // The marker stands before the value; an applicability error points at the key, just before it.
        (string json, int line, int column) = Unmark(text);
        SceneFileError error = Assert.Single(Fail(json).Errors);
        Assert.Equal(line, error.Line);
        Assert.Equal(column - (p.Leaf.Length + 4), error.Column);
        Assert.Contains($"{p.Leaf} applies only to", error.Problem);
        Assert.Contains($"not to {kind}", error.Problem);
    }

    /// <summary>The bundled scenes and the GYOTO benchmark scene keep loading (their metrics use only keys that apply).</summary>
    [Fact]
    public void BundledAndBenchmarkScenesLoad()
    {
        string[] files = [.. Directory.GetFiles(RepositoryFile("scenes"), "*.json"), RepositoryFile("bench/gyoto/kerr-disk-128.json")];
        Assert.True(files.Length > 10);
        foreach (string file in files) SceneFileLoader.Load(file);
        Assert.Equal(MetricKind.Interstellar, SceneFileLoader.Load(RepositoryFile("scenes/wormhole.json")).Metric!.Kind);
    }

    /// <summary>A valid value other than the default, and how the scene file writes it.</summary>
    private static (MetricValue Value, string Json) Sample(MetricParameter p)
    {
        MetricValue d = p.Default;
        string[] flat = ["-1", "0", "0", "0", "1", "0", "0", "1", "0", "1"];
        string other = p.Type == MetricValueType.Choice ? p.Choices.First(c => c != p.Format(d)) : "";
        (MetricValue value, string? json) = p.Type switch
        {
            MetricValueType.Number => (MetricValue.OfNumber(d.Number + 0.5), null),
            MetricValueType.WholeNumber => (MetricValue.OfWholeNumber(d.WholeNumber + 3), null),
            MetricValueType.Boolean => (MetricValue.OfBoolean(!d.Boolean), null),
            MetricValueType.Choice => (MetricValue.OfChoice(other), $"\"{other}\""),
            MetricValueType.Color => (MetricValue.OfColor(new(0.25, 0.5, 2)), "[0.25, 0.5, 2]"),
            _ => (MetricValue.OfFormulas(flat), "[" + string.Join(", ", flat.Select(f => $"\"{f}\"")) + "]"),
        };
        return (value, json ?? p.Format(value));
    }
}
