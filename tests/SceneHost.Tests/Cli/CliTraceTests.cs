using System;
using System.Linq;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// <c>trace --json</c> through luneburg.json: lens n = √(2 − (r/R)²), R = 0.8, centre (0, 0.9, 1); back wall front face
/// at z = −1.9; floor y = 0; RK4 with step 0.03.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliTraceTests
{
    private static readonly Double3 LensCentre = new(0, 0.9, 1);
    private const double LensRadius = 0.8;

    private static JsonElement Trace(string from, string dir)
    {
        CliResult r = CliRunner.Run("trace", BundledScenes.Scene("luneburg"), "--from", from, "--dir", dir, "--json");
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.Equal("", r.StdErr);
        using var doc = JsonDocument.Parse(r.StdOut);
        return doc.RootElement.Clone();
    }

    [Fact]
    public void JsonHasEveryDocumentedField()
    {
        JsonElement t = Trace("0,1.3,4", "0,0,-1");
        Assert.Equal(JsonValueKind.String, t.GetProperty("termination").ValueKind);
        Assert.Equal(JsonValueKind.Number, t.GetProperty("termination_code").ValueKind);
        JsonVector.Get(t, "final_position");
        Double3 dir = JsonVector.Get(t, "final_direction");
        Assert.True(Math.Abs(dir.Length() - 1) < 1e-9, $"final direction not unit: {dir}"); // the integrator renormalises
        Assert.True(t.GetProperty("path_length").GetDouble() > 0);
        Assert.True(t.GetProperty("steps").GetInt32() > 0);
        JsonElement segments = t.GetProperty("segments");
        Assert.Equal(JsonValueKind.Array, segments.ValueKind);
        Assert.Equal(t.GetProperty("segment_count").GetInt32(), segments.GetArrayLength());
        foreach (JsonElement s in segments.EnumerateArray())
        {
            JsonVector.Get(s, "a");
            JsonVector.Get(s, "b");
            Assert.True(s.GetProperty("traveled_b").GetDouble() >= 0);
            Assert.True(s.GetProperty("radius_bound").GetDouble() >= 0);
        }
        Assert.Equal(JsonValueKind.Object, t.GetProperty("hit").ValueKind);
        Assert.Equal("DOPRI5", t.GetProperty("integrator").GetString()); // luneburg's own
    }

    [Fact]
    public void AxialRayThroughTheLensHitsTheBackWallStraightAhead()
    {
        // On the lens axis the gradient of n is parallel to the ray, so by symmetry the ray never leaves the axis:
        // it hits the wall's front face at (0, 0.9, −1.9) after 4 − (−1.9) = 5.9 units. Only rounding separates it.
        JsonElement t = Trace("0,0.9,4", "0,0,-1");
        Assert.Equal("hit", t.GetProperty("termination").GetString());
        Assert.Equal(1, t.GetProperty("termination_code").GetInt32());
        JsonElement hit = t.GetProperty("hit");
        Assert.Equal("objects/backWall", hit.GetProperty("entity").GetString());
        AssertClose(new Double3(0, 0.9, -1.9), JsonVector.Get(hit, "position"), 1e-9);
        AssertClose(new Double3(0, 0.9, -1.9), JsonVector.Get(t, "final_position"), 1e-9);
        AssertClose(new Double3(0, 0, 1), JsonVector.Get(hit, "normal"), 1e-12);
        Assert.Equal(5.9, t.GetProperty("path_length").GetDouble(), 9);
        Assert.Equal(t.GetProperty("path_length").GetDouble(), hit.GetProperty("path_length").GetDouble());
        Assert.Equal("objects/backWall", RenderedInstancePaths()[hit.GetProperty("instance").GetInt32()]);
    }

    /// <summary>The instance table of a render's stats: trace's hit instance must index the same list.</summary>
    private static string[] RenderedInstancePaths()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run("render", BundledScenes.Scene("luneburg"), "-o", dir.File("x.png"), "--width", "2", "--height", "2",
            "--stats", dir.File("s.json"), "-q");
        Assert.True(r.ExitCode == 0, r.ToString());
        using var stats = JsonDocument.Parse(System.IO.File.ReadAllBytes(dir.File("s.json")));
        return stats.RootElement.GetProperty("instances").EnumerateArray().Select(e => e.GetString()!).ToArray();
    }

    [Theory]
    [InlineData(0.1)]
    [InlineData(0.4)]
    [InlineData(0.7)]
    public void ParallelRayLeavesTheLensThroughItsFarPole(double offset)
    {
        // The Luneburg lens focuses every ray parallel to an axis onto the opposite point of its surface, here
        // (0, 0.9, 0.2); afterwards the ray is straight, so its last line must pass through that pole. Observed misses
        // are 3e-5…2e-4 (RK4 at h = 0.03 plus the first-order kink where ∇n jumps at the lens surface); 2e-3 leaves
        // a margin of 10 while a ray missing focus by a visible amount (a wrong profile or a sign error) fails.
        JsonElement t = Trace(string.Create(System.Globalization.CultureInfo.InvariantCulture, $"0,{0.9 + offset},4"), "0,0,-1");
        Assert.Equal("hit", t.GetProperty("termination").GetString());
        Double3 p = JsonVector.Get(t, "final_position"), u = JsonVector.Get(t, "final_direction");
        Double3 pole = LensCentre - new Double3(0, 0, LensRadius);
        Double3 v = pole - p;
        double miss = (v - u * Double3.Dot(v, u)).Length();
        Assert.True(miss < 2e-3, $"last ray line misses the far pole by {miss}");
        AssertPathLengthMatchesChords(t, maxCurvature: 1 / LensRadius);
    }

    [Fact]
    public void RayTowardsTheSkyEscapes()
    {
        JsonElement t = Trace("0,1.1,4", "0.2,1,0.1");
        Assert.Equal("escaped", t.GetProperty("termination").GetString());
        Assert.Equal(0, t.GetProperty("termination_code").GetInt32());
        Assert.Equal(JsonValueKind.Null, t.GetProperty("hit").ValueKind);
        // It never comes near the lens, so it keeps its direction exactly (normalised).
        AssertClose(new Double3(0.2, 1, 0.1).Normalized(), JsonVector.Get(t, "final_direction"), 1e-12);
        // luneburg.json keeps the default escape radius of 200.
        Assert.True(JsonVector.Get(t, "final_position").Length() >= 199.9, "escaped before the escape radius");
        AssertPathLengthMatchesChords(t, maxCurvature: 0);
    }

    [Fact]
    public void VacuumRayPathLengthIsExactlyTheChordSum()
    {
        // x = 2.5 passes far from the lens (|x| > 0.8): a straight ray to the wall, 5.9 long.
        JsonElement t = Trace("2.5,2,4", "0,0,-1");
        Assert.Equal("objects/backWall", t.GetProperty("hit").GetProperty("entity").GetString());
        Assert.Equal(5.9, t.GetProperty("path_length").GetDouble(), 12);
        AssertPathLengthMatchesChords(t, maxCurvature: 0);
    }

    /// <summary>
    /// path_length is arc length; each segment's chord is shorter. By Schur's comparison theorem a curve of length L with
    /// curvature ≤ κ has a chord ≥ the circular arc's, (2/κ)·sin(κL/2), so arc − chord ≤ κ²L³/24 per segment. Segments
    /// with a zero radius bound are straight (the transport certifies it) and contribute nothing. For the Luneburg lens
    /// κ = |∇n⊥|/n ≤ r/(R²n²) ≤ 1/R. The 1e-9 slack covers rounding of positions summed over a few dozen segments.
    /// </summary>
    private static void AssertPathLengthMatchesChords(JsonElement t, double maxCurvature)
    {
        double chords = 0, bound = 0, previous = 0;
        foreach (JsonElement s in t.GetProperty("segments").EnumerateArray())
        {
            Double3 a = JsonVector.Get(s, "a"), b = JsonVector.Get(s, "b");
            double traveled = s.GetProperty("traveled_b").GetDouble();
            double arc = traveled - previous;
            previous = traveled;
            chords += (b - a).Length();
            if (s.GetProperty("radius_bound").GetDouble() > 0) bound += maxCurvature * maxCurvature * arc * arc * arc / 24;
        }
        double pathLength = t.GetProperty("path_length").GetDouble();
        Assert.Equal(pathLength, previous, 12); // the last segment ends where the ray ends
        double excess = pathLength - chords;
        Assert.True(excess >= -1e-9 && excess <= bound + 1e-9, $"arc − chords = {excess}, allowed [0, {bound}]");
    }

    private static void AssertClose(Double3 expected, Double3 actual, double tolerance) =>
        Assert.True((expected - actual).Length() <= tolerance, $"expected {expected}, got {actual}");
}
