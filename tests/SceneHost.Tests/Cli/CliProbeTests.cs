using System;
using System.Globalization;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary><c>probe --json</c> against the closed form of luneburg.json's lens: n = √(2 − (r/R)²), R = 0.8, centre (0, 0.9, 1).</summary>
[Collection(ConsoleCollection.Name)]
public class CliProbeTests
{
    private static readonly Double3 Centre = new(0, 0.9, 1);
    private const double R = 0.8;

    // The snapshot stores field parameters as float32 (relative rounding ≤ 6e-8); n and ∇n move by less than 1e-7
    // through that rounding, so 1e-6 is safe while any wrong formula or frame misses by far more.
    private const double Tolerance = 1e-6;

    private static JsonElement Probe(Double3 at, Double3? dir = null)
    {
        var inv = CultureInfo.InvariantCulture;
        string[] args = ["probe", BundledScenes.Scene("luneburg"), "--at", string.Create(inv, $"{at.X:R},{at.Y:R},{at.Z:R}"), "--json"];
        if (dir is { } d) args = [.. args, "--dir", string.Create(inv, $"{d.X:R},{d.Y:R},{d.Z:R}")];
        CliResult r = CliRunner.Run(args);
        Assert.True(r.ExitCode == 0, r.ToString());
        using var doc = JsonDocument.Parse(r.StdOut);
        return doc.RootElement.Clone();
    }

    [Theory]
    [InlineData(0.3, 1.1, 0.8)]
    [InlineData(0, 0.9, 1)] // the centre: n = √2, ∇n = 0
    [InlineData(-0.5, 0.5, 1.3)]
    public void IndexInsideTheLensFollowsTheClosedForm(double x, double y, double z)
    {
        var at = new Double3(x, y, z);
        Double3 q = at - Centre;
        double n = Math.Sqrt(2 - q.LengthSquared() / (R * R));
        Double3 gradient = q * (-1 / (R * R * n)); // ∇n = −q/(R²n) from n² = 2 − |q|²/R²

        JsonElement p = Probe(at);

        Assert.True(Math.Abs(p.GetProperty("n").GetDouble() - n) < Tolerance, $"n = {p.GetProperty("n").GetDouble()}, expected {n}");
        Assert.True((JsonVector.Get(p, "gradient") - gradient).Length() < Tolerance, $"∇n = {JsonVector.Get(p, "gradient")}, expected {gradient}");
        // Without --dir the acceleration is ∇n/n = ∇ ln n.
        Assert.True((JsonVector.Get(p, "acceleration") - gradient / n).Length() < Tolerance);
        JsonElement candidates = p.GetProperty("candidates");
        Assert.Equal(1, candidates.GetArrayLength());
        Assert.Equal("fields/lens", candidates[0].GetProperty("field").GetString());
        Assert.True(Math.Abs(candidates[0].GetProperty("delta_n").GetDouble() - (n - 1)) < Tolerance);
    }

    [Fact]
    public void AccelerationAlongAGivenDirectionIsItsNormalPart()
    {
        // For a unit-speed ray, d²r/ds² = (∇n − (∇n·t)t)/n is perpendicular to t.
        var at = new Double3(0.3, 1.1, 0.8);
        Double3 t = new Double3(1, 2, -2).Normalized();
        Double3 q = at - Centre;
        double n = Math.Sqrt(2 - q.LengthSquared() / (R * R));
        Double3 g = q * (-1 / (R * R * n));
        Double3 expected = (g - t * Double3.Dot(g, t)) / n;

        Double3 a = JsonVector.Get(Probe(at, new Double3(1, 2, -2)), "acceleration");

        Assert.True((a - expected).Length() < Tolerance, $"acceleration {a}, expected {expected}");
        Assert.True(Math.Abs(Double3.Dot(a, t)) < Tolerance);
    }

    [Theory]
    [InlineData(3, 0.5, 3)]
    [InlineData(0, 5, 1)]
    public void OutsideEveryFieldIsVacuumWithNoCandidates(double x, double y, double z)
    {
        JsonElement p = Probe(new Double3(x, y, z));
        Assert.Equal(1.0, p.GetProperty("n").GetDouble());
        Assert.Equal(new Double3(0, 0, 0), JsonVector.Get(p, "gradient"));
        Assert.Equal(0, p.GetProperty("candidates").GetArrayLength());
    }

    [Fact]
    public void TextOutputSaysVacuumOutsideFields()
    {
        CliResult r = CliRunner.Run("probe", BundledScenes.Scene("luneburg"), "--at", "3,0.5,3");
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.Contains("n = 1 at", r.StdOut);
        Assert.Contains("vacuum", r.StdOut);
    }
}
