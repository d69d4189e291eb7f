using System;
using System.Linq;
using System.Text.Json;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scene.MetricParameters;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using XPrimeRay.SceneHost.Tracing;
using Xunit;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// <c>xprimeray trace</c>'s metric options come from the metric parameter declarations: each is listed in the help,
/// checked by the scene reader's rules (the same words for the same mistake), and echoed in "metric_settings".
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliMetricParameterOptionsTests
{
    [Fact]
    public void HelpListsEveryPerRayParameterAsAnOption()
    {
        CliResult r = CliRunner.Run("trace", "--help");
        Assert.Equal(0, r.ExitCode);
        foreach (MetricTraceOption o in MetricTraceOption.All) Assert.Contains(o.Name, r.StdOut);
        Assert.Contains("--disk <INNER,OUTER>", r.StdOut);
        Assert.Contains("--observer <static|zamo|circular>", r.StdOut);
        Assert.Contains("--horizon-radius", r.StdOut);
        Assert.DoesNotContain("--temperature", r.StdOut); // colours an image, not a ray
        Assert.DoesNotContain("--redshift", r.StdOut);
    }

    /// <summary>RELATIVITY.md § Single rays names every metric option (so its list stays true as declarations change).</summary>
    [Fact]
    public void RelativityDocNamesEveryMetricOption()
    {
        string doc = System.IO.File.ReadAllText(RepositoryFile("docs/RELATIVITY.md"));
        int start = doc.IndexOf("## Single rays", StringComparison.Ordinal);
        string section = doc[start..doc.IndexOf("\n## ", start + 1, StringComparison.Ordinal)];
        string[] missing = MetricTraceOption.All.Select(o => o.Name).Where(n => !section.Contains($"`{n}")).ToArray();
        Assert.Empty(missing);
    }

    /// <summary>A mistake in a scene's "metric" and the same mistake as an option are reported in the same words.</summary>
    [Theory]
    [InlineData("\"type\": \"Ellis\", \"spin\": 0.5", new[] { "--metric", "Ellis", "--spin", "0.5" }, "applies only to Kerr and KerrBL metrics, not to Ellis")]
    [InlineData("\"type\": \"Ellis\", \"throatRadius\": -1", new[] { "--metric", "Ellis", "--throat-radius", "-1" }, "must be greater than 0")]
    [InlineData("\"type\": \"Kerr\", \"observer\": { \"orbitRadius\": 3 }", new[] { "--metric", "Kerr", "--orbit-radius", "3" }, "applies only when")]
    [InlineData("\"type\": \"KerrBL\", \"spin\": 1.5", new[] { "--metric", "KerrBL", "--spin", "1.5" }, "1.5 exceeds the mass 1 (a naked singularity)")]
    [InlineData("\"type\": \"Interstellar\", \"horizonMargin\": 0", new[] { "--metric", "Interstellar", "--horizon-margin", "0" },
        "applies only to Schwarzschild, Kerr, KerrBL and Expression metrics, not to Interstellar")]
    public void SceneKeyAndOptionAreRefusedAlike(string metric, string[] options, string problem)
    {
        SceneFileException scene = Fail(Header + "\"metric\": { " + metric + " } }");
        Assert.Contains(problem, Assert.Single(scene.Errors).Problem);
        CliResult r = CliRunner.Run(["trace", "--from", "20,1,0", "--dir", "-1,0,0", .. options, "--json"]);
        Assert.True(r.ExitCode == 2, r.ToString());
        Assert.Contains(problem, r.StdErr);
    }

    /// <summary>"metric_settings" holds every parameter in effect, by its snake_case name, with the traced values.</summary>
    [Fact]
    public void ReportEchoesEveryParameterInEffect()
    {
        JsonElement t = CliRunner.TraceJson("--metric", "Kerr", "--spin", "0.5", "--from", "30,0,2", "--dir", "-1,0.2,0", "--observer", "circular",
            "--disk", "6,20", "--escape-radius", "60");
        JsonElement s = t.GetProperty("metric_settings");
        var expected = new MetricDesc { Spin = 0.5, Observer = RendererCore.Scene.ObserverKind.Circular, EscapeRadius = 60, Disk = new AccretionDiskDesc() };
        Assert.Equal(MetricParameterTable.InEffect(expected).Select(p => p.JsonName), s.EnumerateObject().Select(p => p.Name));
        Assert.Equal("circular", s.GetProperty("observer").GetString());
        Assert.Equal(0, s.GetProperty("orbit_radius").GetDouble());
        Assert.Equal("Blackbody", s.GetProperty("disk_coloring").GetString());
        Assert.Equal(8000, s.GetProperty("disk_temperature").GetDouble());
        Assert.True(s.GetProperty("redshift").GetBoolean());
        Assert.Equal(1e-8, s.GetProperty("tolerance").GetDouble());
        Assert.False(s.TryGetProperty("disk_inner_color", out _));
    }

    /// <summary>
    /// --components gives an Expression metric its formulas on the command line: the ray is the one traced through a
    /// scene file with the same formulas (same compiled metric, same steps: identical numbers, so exact equality).
    /// The metric is the weak-field isotropic form of a mass M = 1 (g_tt = −(1 − 2/r), g_ii = 1 + 2/r).
    /// </summary>
    [Fact]
    public void ComponentsOptionTracesLikeTheSceneFile()
    {
        const string r = "sqrt(x^2 + y^2 + z^2)";
        string[] formulas = [$"-1 + 2/{r}", "0", "0", "0", $"1 + 2/{r}", "0", "0", $"1 + 2/{r}", "0", $"1 + 2/{r}"];
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("weak.json", Header + "\"metric\": { \"type\": \"Expression\", \"horizonRadius\": 2, \"components\": ["
            + string.Join(", ", formulas.Select(f => $"\"{f}\"")) + "] } }");
        string[] ray = ["--from", "30,0,0", "--dir", "-1,0.25,0", "--escape-radius", "100"];
        JsonElement fromScene = CliRunner.TraceJson([scene, .. ray]);
        JsonElement fromOptions = CliRunner.TraceJson(["--metric", "Expression", "--components", string.Join("; ", formulas), "--horizon-radius", "2", .. ray]);
        Assert.Equal("escaped", fromScene.GetProperty("termination").GetString());
        Assert.Equal(fromScene.GetProperty("final_position").GetRawText(), fromOptions.GetProperty("final_position").GetRawText());
        Assert.Equal(fromScene.GetProperty("steps").GetInt32(), fromOptions.GetProperty("steps").GetInt32());
        Assert.Equal(formulas, fromOptions.GetProperty("metric_settings").GetProperty("components").EnumerateArray().Select(e => e.GetString()));
        // The ray bent (the formulas mattered): it no longer runs along its launch direction.
        JsonElement d = fromOptions.GetProperty("final_direction");
        Assert.True(Math.Abs(d[1].GetDouble() / d[0].GetDouble() + 0.25) > 1e-3, $"final direction {d}");
    }
}
