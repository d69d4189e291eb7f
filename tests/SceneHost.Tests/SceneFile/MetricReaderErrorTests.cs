using System;
using System.Linq;
using System.Text.Json;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;
using static XPrimeRay.SceneHost.Tests.SceneFile.SceneFileTestSupport;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>
/// The scene file's "metric": each bad value one error at the marked token with its JSON path and a fix; and an
/// Expression metric (Schwarzschild written out in Kerr–Schild form) that renders and traces like the built-in one.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class MetricReaderErrorTests(ITestOutputHelper output)
{

    [Theory]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"mass\": 1, \"spin\": §1.5 } }", "$.metric.spin", "spin 1.5 exceeds the mass 1 (a naked singularity)", "use |spin| ≤ mass")]
    [InlineData("\"metric\": { \"type\": \"KerrBL\", \"mass\": 2, \"spin\": §-2.5 } }", "$.metric.spin", "spin -2.5 exceeds the mass 2", "")]
    [InlineData("\"metric\": §{ \"type\": \"Expression\" } }", "$.metric", "an Expression metric needs components", "give 10 formulas")]
    [InlineData("\"metric\": { \"type\": \"Expression\", \"components\": [\"-1\", \"0\", \"0\", \"0\", §\"1 + * x\", \"0\", \"0\", \"1\", \"0\", \"1\"] } }",
        "$.metric.components[4]", "metric component '1 + * x' does not parse", "use variables t, x, y, z")]
    [InlineData("\"metric\": { \"type\": \"Expression\", \"components\": [\"-1\", \"0\", \"0\", \"0\", \"1\", \"0\", \"0\", \"1\", \"0\", §\"w + 1\"] } }",
        "$.metric.components[9]", "metric component 'w + 1' does not parse", "")]
    [InlineData("\"metric\": { \"type\": \"Expression\", \"components\": §[\"-1\", \"1\"] } }", "$.metric.components", "'components' has 2 formulas, not 10", "g_tt, g_tx")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"disk\": { \"innerRadius\": 10, \"outerRadius\": §5 } } }", "$.metric.disk.outerRadius", "outerRadius (5) must exceed innerRadius (10)", "make innerRadius < outerRadius")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"disk\": { \"innerRadius\": 8, \"outerRadius\": §8 } } }", "$.metric.disk.outerRadius", "outerRadius (8) must exceed innerRadius (8)", "")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"disk\": { \"innerRadius\": 30 } } }", "$.metric.disk.outerRadius", "", "", true)]
    [InlineData("\"metric\": { \"type\": §\"Kerrr\" } }", "$.metric.type", "unknown metric type 'Kerrr'", "did you mean 'Kerr'?")]
    [InlineData("\"metric\": { \"type\": §\"wormhole\" } }", "$.metric.type", "unknown metric type 'wormhole'", "Ellis, Interstellar")]
    [InlineData("\"metric\": §{ \"mass\": 1 } }", "$.metric", "the metric has no 'type'", "add \"type\": one of Minkowski, Schwarzschild, Kerr")]
    [InlineData("\"metric\": { \"type\": \"Ellis\", §\"throatRadus\": 2 } }", "$.metric.throatRadus", "unknown key 'throatRadus'", "did you mean 'throatRadius'?")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"tolerance\": §-1e-8 } }", "$.metric.tolerance", "tolerance must be at least 1E-14", "")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"tolerance\": §0 } }", "$.metric.tolerance", "tolerance must be at least 1E-14", "")]
    [InlineData("\"metric\": { \"type\": \"Ellis\", \"throatRadius\": §-1 } }", "$.metric.throatRadius", "throatRadius must be greater than 0", "")]
    [InlineData("\"metric\": { \"type\": \"Interstellar\", \"halfLength\": §-0.2 } }", "$.metric.halfLength", "halfLength must not be negative", "")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"mass\": §0 } }", "$.metric.mass", "mass must be greater than 0", "")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"integrator\": §\"Euler\" } }", "$.metric.integrator", "unknown geodesic integrator 'Euler'", "RK4, RKF45, DOPRI5")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"observer\": { \"kind\": §\"orbiting\" } } }", "$.metric.observer.kind", "unknown observer kind 'orbiting'", "allowed values: static, zamo, circular")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"maxSteps\": §0 } }", "$.metric.maxSteps", "maxSteps must be at least 1", "")]
    [InlineData("\"metric\": { \"type\": \"Kerr\", \"projectEvery\": §-1 } }", "$.metric.projectEvery", "projectEvery must not be negative but is -1", "use 0 or a positive value")]
    public void BadMetricValueIsOneErrorAtTheMarkedToken(string body, string jsonPath, string problem, string fix, bool valid = false)
    {
        if (valid)
        {
            // The default outerRadius (20) below a given innerRadius (30) is the same mistake, with no token to mark:
            // reported at the disk object.
            SceneFileException e = Fail(Header + body);
            SceneFileError error = Assert.Single(e.Errors);
            Assert.Equal("$.metric.disk", error.JsonPath);
            Assert.Contains("outerRadius (20) must exceed innerRadius (30)", error.Problem);
            return;
        }
        SceneFileError err = ExpectSingleError(Header + body, jsonPath, problem);
        Assert.Contains(fix, err.Fix);
    }

    // ---- an Expression metric equal to the built-in Schwarzschild -----------------------------------------------

    /// <summary>Schwarzschild (M = 1) in ingoing Kerr–Schild form, g = η + (2M/r) l l with l_μ = (1, x/r, y/r, z/r).</summary>
    private static readonly string[] KerrSchildSchwarzschild =
    [
        "-1 + 2/sqrt(x^2 + y^2 + z^2)",
        "2*x/(x^2 + y^2 + z^2)", "2*y/(x^2 + y^2 + z^2)", "2*z/(x^2 + y^2 + z^2)",
        "1 + 2*x^2/(x^2 + y^2 + z^2)^1.5", "2*x*y/(x^2 + y^2 + z^2)^1.5", "2*x*z/(x^2 + y^2 + z^2)^1.5",
        "1 + 2*y^2/(x^2 + y^2 + z^2)^1.5", "2*y*z/(x^2 + y^2 + z^2)^1.5",
        "1 + 2*z^2/(x^2 + y^2 + z^2)^1.5",
    ];

    private static string SceneText(string metric) => Header + $$"""
          "camera": { "position": [30, 0, 3], "lookAt": [0, 0, 0], "up": [0, 0, 1], "fovY": 40, "resolution": [8, 8] },
          "background": { "type": "gradient", "top": [0.9, 0.5, 0.1], "bottom": [0.1, 0.3, 0.9], "horizon": [0.5, 0.9, 0.5] },
          "metric": { {{metric}}, "tolerance": 1e-9, "escapeRadius": 300 }
        }
        """;

    private static string ExpressionMetricText() =>
        "\"type\": \"Expression\", \"horizonRadius\": 2, \"components\": [" + string.Join(", ", KerrSchildSchwarzschild.Select(c => $"\"{c}\"")) + "]";

    /// <summary>
    /// The 8×8 film of the Expression metric against the built-in Schwarzschild (same KS chart, same horizon r = 2M,
    /// same margin): no failed or abandoned ray, and the same pixels. Both integrate the same equations with exact
    /// Christoffels at tol 1e-9, so sky directions agree to ~1e-8 and the smooth gradient sky to far below 1e-5;
    /// a pixel whose ray grazes the shadow edge could flip, so one such pixel is allowed. Measured: identical films
    /// (52 of 64 rays escape in both; worst channel difference 0 in float).
    /// </summary>
    [Fact]
    public void ExpressionSchwarzschildRendersLikeTheBuiltInOne()
    {
        SceneDescription expression = Load(SceneText(ExpressionMetricText()));
        Assert.Equal(MetricKind.Expression, expression.Metric!.Kind);
        Assert.Equal(10, expression.Metric.Components!.Count);
        SceneDescription builtIn = Load(SceneText("\"type\": \"Schwarzschild\""));

        (FilmBuffer a, RenderStats sa) = Render(expression);
        (FilmBuffer b, RenderStats sb) = Render(builtIn);
        foreach (RenderStats s in new[] { sa, sb })
        {
            Assert.Equal(64, s.Rays);
            Assert.Equal(0, s.NumericalFailures);
            Assert.Equal(0, s.MaxStepsReached);
        }
        Assert.All(a.Radiance, v => Assert.True(float.IsFinite(v)));
        int differing = 0;
        double worst = 0;
        for (int p = 0; p < 64; p++)
        {
            double d = 0;
            for (int c = 0; c < 3; c++) d = Math.Max(d, Math.Abs(a.Radiance[3 * p + c] - b.Radiance[3 * p + c]));
            worst = Math.Max(worst, d);
            if (d > 1e-5) differing++;
        }
        output.WriteLine($"{differing} of 64 pixels differ by > 1e-5; worst {worst:E2}; escaped {sa.Escaped} vs {sb.Escaped}");
        Assert.True(differing <= 1, $"{differing} pixels differ (worst {worst})");
        Assert.True(sa.Escaped is > 0 and < 64, "the film should show both the shadow and the sky");
    }

    private static (FilmBuffer, RenderStats) Render(SceneDescription s)
    {
        var stats = new RenderStats();
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 1 }, stats);
        return (film, stats);
    }

    /// <summary>
    /// One ray through the Expression scene (xprimeray trace SCENE) and through --metric Schwarzschild: same launch
    /// b = r sin ψ/√(1 − 2M/r) (static observer, 1e-9 relative: tetrad rounding) and the same outgoing asymptote. The
    /// rays stop at different radii r_f past the escape radius, so each azimuth is carried to infinity by the flat
    /// asymptote φ + asin(b/r_f); the neglected curvature beyond r_f is O(Mb²/r_f³)·Δr ≲ 1e-7 rad at r_f ≈ 300 (b ≈ 7,
    /// Δr ≲ 30) — the bound 1e-6 covers it, while a wrong sign in one off-diagonal formula changes φ by O(0.1).
    /// Measured: 3e-15 (the adaptive controller took the same steps, so both stopped at the same r_f).
    /// </summary>
    [Fact]
    public void ExpressionSchwarzschildTracesLikeTheBuiltInOne()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("expr.json", SceneText(ExpressionMetricText()));
        string[] ray = ["--from", "30,0,0", "--dir", "-1,0.25,0", "--tol", "1e-10", "--json"];
        JsonElement e = Trace(["trace", scene, .. ray]);
        JsonElement s = Trace(["trace", "--metric", "Schwarzschild", "--escape-radius", "300", .. ray]);
        Assert.Equal("Expression", e.GetProperty("metric").GetString());
        Assert.Equal("escaped", e.GetProperty("termination").GetString());
        Assert.Equal("escaped", s.GetProperty("termination").GetString());
        double b = 30 * (0.25 / Math.Sqrt(1.0625)) / Math.Sqrt(1 - 2.0 / 30);
        foreach (JsonElement t in new[] { e, s })
            Assert.True(Math.Abs(Math.Abs(t.GetProperty("impact_parameter").GetDouble()) - b) < 1e-9 * b, $"b = {t.GetProperty("impact_parameter")}");
        double ae = Asymptote(e, b), asch = Asymptote(s, b);
        output.WriteLine($"asymptotic azimuth: Expression {ae:R}, Schwarzschild {asch:R}, Δ = {ae - asch:E2}");
        Assert.True(Math.Abs(ae - asch) < 1e-6, $"Expression {ae:R} vs Schwarzschild {asch:R}");
    }

    private static double Asymptote(JsonElement t, double b)
    {
        var p = JsonVector.Get(t, "final_position");
        double r = p.Length(), phi = Math.Atan2(p.Y, p.X);
        Assert.True(r >= 300, $"stopped at r = {r}");
        return phi + Math.Asin(b / r);
    }

    private static JsonElement Trace(string[] args)
    {
        CliResult r = CliRunner.Run(args);
        Assert.True(r.ExitCode == 0, r.ToString());
        using var doc = JsonDocument.Parse(r.StdOut);
        return doc.RootElement.Clone();
    }
}
