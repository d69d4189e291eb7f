using System;
using System.IO;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// <c>xprimeray trace --metric … --json</c> and <c>--segments FILE</c> in curved spacetime, checked against closed
/// forms for a static observer in the equatorial plane of the Kerr–Schild chart (M = 1), where the local frame is
/// simple: at (r₀, 0, 0) the scene +z axis is orthogonal to the static 4-velocity and to the other axes, and ∂_z
/// is −∂_θ/r (r the Boyer–Lindquist radius, √(r₀² − a²)), with g_θθ = Σ = r². The photon has unit energy in the
/// observer's frame, so E = √(−g_tt) = √(1 − 2M/r).
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliGeodesicTraceTests
{
    private static JsonElement Trace(params string[] args) => CliRunner.TraceJson(args);

    private static double Norm3(JsonElement four) =>
        Math.Sqrt(four[1].GetDouble() * four[1].GetDouble() + four[2].GetDouble() * four[2].GetDouble() + four[3].GetDouble() * four[3].GetDouble());

    [Fact]
    public void SchwarzschildJsonReportsChartImpactParameterAndDrift()
    {
        // Static observer at r = 50 looking inward at 16.7° off radial (local direction (−1, 0.3, 0)/√1.09): along
        // +y the KS spatial metric is Euclidean (n_y = 0), so b = r sinψ / √(1 − 2M/r) exactly.
        JsonElement t = Trace("--metric", "Schwarzschild", "--mass", "1", "--from", "50,0,0", "--dir", "-1,0.3,0", "--tol", "1e-10");
        double b = 50 * (0.3 / Math.Sqrt(1.09)) / Math.Sqrt(1 - 2.0 / 50);
        Assert.Equal("escaped", t.GetProperty("termination").GetString());
        Assert.Equal("Schwarzschild", t.GetProperty("metric").GetString());
        JsonElement chart = t.GetProperty("chart");
        Assert.Equal("cartesian", chart.GetProperty("coordinates").GetString());
        Assert.Equal(1, chart.GetProperty("side").GetInt32());
        Assert.Equal("near", chart.GetProperty("side_name").GetString());
        // The launch is exact up to the tetrad's rounding (1e-12 orthonormality): 1e-9 relative.
        Assert.True(Math.Abs(Math.Abs(t.GetProperty("impact_parameter").GetDouble()) - b) < 1e-9 * b,
            $"b = {t.GetProperty("impact_parameter").GetDouble():R}, expected ±{b:R}");
        // "energy" is the final E: launch value plus the integration drift (measured 2e-11 at tol 1e-10).
        Assert.Equal(Math.Sqrt(1 - 2.0 / 50), t.GetProperty("energy").GetDouble(), 9);
        // In the equatorial plane Q = L² − L_z² = 0 (the value only rounds).
        Assert.True(Math.Abs(t.GetProperty("carter_q").GetDouble()) < 1e-9 * b * b);
        // Kerr–Schild x, y, z are the scene coordinates, so the final chart radius is the final scene radius.
        JsonElement final4 = t.GetProperty("final_chart_coordinates");
        Assert.Equal(4, final4.GetArrayLength());
        Assert.Equal(JsonVector.Get(t, "final_position").Length(), Norm3(final4), 9);
        Assert.True(Norm3(final4) >= 1000, "escaped beyond the default escape radius");
        Assert.Equal(4, t.GetProperty("final_chart_momentum").GetArrayLength());
        // DOPRI5 at 1e-10 over a few hundred steps: drifts ~1e-10 or below; 1e-7 is a loose but failing bound
        // (a wrong sign or a missing Christoffel term gives O(1) drift).
        double maxNull = t.GetProperty("max_null_violation").GetDouble();
        Assert.InRange(maxNull, 0, 1e-7);
        JsonElement drift = t.GetProperty("drift");
        Assert.InRange(drift.GetProperty("energy").GetDouble(), 0, 1e-7);
        Assert.InRange(drift.GetProperty("angular_momentum_z").GetDouble(), 0, 1e-7);
        Assert.InRange(drift.GetProperty("carter_q").GetDouble(), 0, 1e-7);
        Assert.False(t.GetProperty("hit_disk").GetBoolean());
        // Sky redshift for an observer at r = 50 seeing a static source at infinity: g = 1/√(1 − 2M/r).
        Assert.Equal(1 / Math.Sqrt(1 - 2.0 / 50), t.GetProperty("infinity_frequency_ratio").GetDouble(), 9);
    }

    [Fact]
    public void KerrJsonCarterConstantMatchesTheLaunchFrame()
    {
        const double a = 0.9, r0 = 60;
        double r = Math.Sqrt(r0 * r0 - a * a); // BL radius at (r0, 0, 0)
        var n = new Double3(-1, 0.2, 0.4);
        double nz = n.Z / n.Length();
        JsonElement t = Trace("--metric", "Kerr", "--mass", "1", "--spin", "0.9", "--from", "60,0,0", "--dir", "-1,0.2,0.4", "--tol", "1e-10");
        // Q = p_θ² at the equator, p_θ = r·p(e_z) = ±r·n_z (unit local energy); E = √(1 − 2M/r) for a static observer.
        Assert.Equal(r * r * nz * nz, t.GetProperty("carter_q").GetDouble(), 8);
        Assert.Equal(Math.Sqrt(1 - 2 / r), t.GetProperty("energy").GetDouble(), 9); // final E (drift 2e-11)
        Assert.Equal("Kerr", t.GetProperty("metric").GetString());
        Assert.InRange(t.GetProperty("drift").GetProperty("carter_q").GetDouble(), 0, 1e-7);
        Assert.InRange(t.GetProperty("max_null_violation").GetDouble(), 0, 1e-7);
    }

    [Fact]
    public void SegmentsFileHoldsTheWholeContiguousChain()
    {
        using var dir = new OutputFolder();
        string file = dir.File("chain.json");
        JsonElement t = Trace("--metric", "Kerr", "--mass", "1", "--spin", "0.9", "--from", "40,0,3", "--dir", "-1,0.1,-0.05",
            "--segments", file);
        using var doc = JsonDocument.Parse(File.ReadAllBytes(file));
        JsonElement root = doc.RootElement;
        Assert.Equal(t.GetProperty("termination").GetString(), root.GetProperty("termination").GetString());
        JsonElement segments = root.GetProperty("segments");
        int count = root.GetProperty("segment_count").GetInt32();
        Assert.Equal(t.GetProperty("segment_count").GetInt32(), count);
        Assert.Equal(count, segments.GetArrayLength());
        Assert.True(count > 10);
        // Starts at --from, each segment starts where the last ended, path length grows, ends at the final position.
        Assert.Equal(0, (JsonVector.Get(segments[0], "a") - new Double3(40, 0, 3)).Length(), 12);
        double traveled = 0;
        for (int i = 0; i < count; i++)
        {
            JsonElement s = segments[i];
            if (i > 0) Assert.Equal(JsonVector.Get(segments[i - 1], "b"), JsonVector.Get(s, "a"));
            double tb = s.GetProperty("traveled_b").GetDouble();
            Assert.True(tb >= traveled + (JsonVector.Get(s, "b") - JsonVector.Get(s, "a")).Length() * (1 - 1e-12),
                $"segment {i}: path length {tb} shorter than its chord");
            traveled = tb;
            Assert.True(s.GetProperty("radius_bound").GetDouble() >= 0);
        }
        Assert.Equal(0, (JsonVector.Get(segments[count - 1], "b") - JsonVector.Get(t, "final_position")).Length(), 9);
        Assert.Equal(t.GetProperty("path_length").GetDouble(), traveled, 9);
    }
}
