using System;
using System.IO;
using System.Linq;
using System.Text.Json;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// The Boyer–Lindquist pole fault as a user met it: a ZAMO camera at r = 6.03 M of an a = 0.999 hole, `KerrBL`. Its centre
/// column (b = 0) sends rays over the poles; spherical BL blew them up (`trace`: "horizon" with a null violation of 1e49,
/// two pixels of the render numerical failures). `KerrBL` now integrates in BL's Cartesian form, regular on the axis.
/// </summary>
[Collection(ConsoleCollection.Name)]
public class KerrBoyerLindquistPoleTests(ITestOutputHelper output)
{
    [Fact]
    public void ABZeroRayOverThePoleTracesCleanly()
    {
        // The centre-column pixel of row 31 of a 129² film with fovY 90° looks along (−1, 0, 33/64.5) in the scene.
        CliResult r = CliRunner.Run("trace", "--metric", "KerrBL", "--mass", "1", "--spin", "0.999", "--from", "6.03,0,0",
            "--dir", "-1,0,0.5116279069767442", "--observer", "zamo", "--json");
        Assert.True(r.ExitCode == 0, r.ToString());
        using var doc = JsonDocument.Parse(r.StdOut);
        JsonElement root = doc.RootElement;
        string termination = root.GetProperty("termination").GetString()!;
        double violation = root.GetProperty("max_null_violation").GetDouble();
        output.WriteLine($"termination {termination}, max null violation {violation:E2}, b = {root.GetProperty("impact_parameter").GetDouble():E2}");
        Assert.Equal("horizon", termination);
        // DOPRI5 at the default 1e-8 with a null projection every 8 steps: g(k,k)/(k^t)² stays at the 1e-9 level (measured
        // 2.8e-9 on this ray; spherical BL reached 2e28 here). Bound 1e-6.
        Assert.True(violation < 1e-6, $"max null violation {violation:E2}");
    }

    [Fact]
    public void TheCentreColumnOfTheRenderHasNoFailedRays()
    {
        // The 129²-film's centre column as a 1 × 129 film (the same rays: sy depends on the row alone, sx = 0): spherical BL
        // failed on rows 31 and 97 there.
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("bl.json", """
            { "format": "xprimeray-scene/1",
              "camera": { "position": [6.03, 0, 0], "lookAt": [0, 0, 0], "up": [0, 0, 1], "fovY": 90, "resolution": [1, 129] },
              "metric": { "type": "KerrBL", "mass": 1, "spin": 0.999, "observer": { "kind": "zamo" } } }
            """);
        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("bl.png"), "--aov", "termination=" + dir.File("t.npy"));
        Assert.True(r.ExitCode == 0, r.ToString());
        byte[] file = File.ReadAllBytes(dir.File("t.npy"));
        var h = NpyHeader.Parse(file);
        byte[] term = file.AsSpan(h.DataOffset).ToArray();
        Assert.Equal(129, term.Length);
        // 0 escaped, 4 horizon; 2 (max steps) or 3 (numerical failure) anywhere is the fault.
        string[] bad = Enumerable.Range(0, term.Length).Where(i => term[i] is 2 or 3).Select(i => $"row {i}: {term[i]}").ToArray();
        Assert.True(bad.Length == 0, "failed rays at " + string.Join(", ", bad));
        Assert.Contains(term, t => t == 4);
        Assert.Contains(term, t => t == 0);
    }
}
