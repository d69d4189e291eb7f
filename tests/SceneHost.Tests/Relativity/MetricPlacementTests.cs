using System;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// A metric's placement (centre and spin axis, docs/SCENE_FORMAT.md § placement): read from the scene file, and a rigid
/// motion of the whole set-up — hole and camera moved and turned together — leaves the picture unchanged.
/// </summary>
public class MetricPlacementTests(ITestOutputHelper output)
{
    private static SceneDescription Load(string metricExtra, string camera = "\"position\": [98.4808, 0, 17.3648], \"lookAt\": [0, 0, 0], \"up\": [0, 0, 1]")
    {
        using var dir = new OutputFolder();
        string path = dir.WriteScene("s.json", $$"""
            { "format": "xprimeray-scene/1", "camera": { {{camera}}, "fovY": 28, "resolution": [40, 40] },
              "background": { "type": "solid", "color": [0, 0, 0] },
              "metric": { "type": "Kerr", "spin": 0.9, "disk": { "innerRadius": 6, "outerRadius": 20 } {{metricExtra}} } }
            """);
        return SceneLoading.Load(path);
    }

    [Fact]
    public void AxisTurnsPlusZOntoItAndPositionIsTheCentre()
    {
        Affine3 p = Load(""", "placement": { "position": [5, -3, 2], "axis": [0, 2, 0] }""").Metric!.Placement;
        Assert.True((p.TransformVector(Double3.UnitZ) - Double3.UnitY).Length() < 1e-15, $"+z goes to {p.TransformVector(Double3.UnitZ)}");
        Assert.Equal(new Double3(5, -3, 2), p.T);
        Assert.True(RendererCore.Relativity.Charts.MetricPlacement.IsRigid(p));
        Affine3 r = Load(""", "placement": { "rotation": [-90, 0, 0] }""").Metric!.Placement;
        Assert.True((r.TransformVector(Double3.UnitZ) - Double3.UnitY).Length() < 1e-15, "rotation [-90, 0, 0] should also stand +z on +y");
        Assert.Equal(Affine3.Identity.M00, Load("").Metric!.Placement.M00);
    }

    [Theory]
    [InlineData("""{ "axis": [0, 1, 0], "rotation": [0, 0, 0] }""", "both 'rotation' and 'axis'")]
    [InlineData("""{ "axis": [0, 0, 0] }""", "zero vector")]
    [InlineData("""{ "scale": 2 }""", "unknown key 'scale'")]
    [InlineData("""{ "position": [0, 0] }""", "position")]
    public void BadPlacementsAreLocatedErrors(string placement, string expected)
    {
        var e = Assert.Throws<SceneFileException>(() => Load($$""", "placement": {{placement}}"""));
        Assert.Contains(expected, e.Message);
        Assert.Contains("placement", e.Message);
    }

    /// <summary>
    /// Oracle: Euclidean-motion invariance. The bundled Kerr view (camera 98.5 M away, 80° inclination, disk 6–20 M) is
    /// rendered once with the hole at the origin, axis +z, and once with hole and camera moved by the same rigid motion
    /// (centre (40, −25, 12), axis turned onto (1, 2, 2)/3, plus a roll): the metric's own frame sees the same camera, so
    /// every ray, hit and g is the same up to the rounding of the extra transform (~10⁻¹⁴ relative in positions, which the
    /// tolerance-controlled integration carries into ~10⁻⁹ in radiance, below the film's float32 resolution). Measured: 0
    /// pixels differ and the float32 radiance is identical; bounds: the disk masks equal except at most 2 of 1600 pixels
    /// grazing an edge, radiance within 10⁻⁵ elsewhere.
    /// </summary>
    [Fact]
    public void MovingHoleAndCameraTogetherChangesNothing()
    {
        SceneDescription home = Load("");
        var motion = Affine3.FromTrs(new Double3(40, -25, 12), new Double3(31, -47, 113), Double3.One);
        SceneDescription moved = home with
        {
            Camera = home.Camera with { WorldFromCamera = motion.Compose(home.Camera.WorldFromCamera) },
            Metric = home.Metric! with { Placement = motion },
        };
        FilmBuffer a = Render(home), b = Render(moved);
        int maskDiff = 0, disk = 0;
        double worst = 0;
        for (int p = 0; p < a.Termination.Length; p++)
        {
            if (a.Termination[p] == (byte)TerminationCode.Hit) disk++;
            if (a.Termination[p] != b.Termination[p]) { maskDiff++; continue; }
            for (int c = 0; c < 3; c++) worst = Math.Max(worst, Math.Abs(a.Radiance[3 * p + c] - b.Radiance[3 * p + c]));
        }
        output.WriteLine($"{disk} disk pixels; {maskDiff} differ in termination; worst radiance difference {worst:E2}");
        Assert.True(disk > 200, $"only {disk} disk pixels");
        Assert.True(maskDiff <= 2, $"{maskDiff} pixels changed termination");
        Assert.True(worst < 1e-5, $"radiance differs by {worst}");
        // Scenario check: the moved camera without the placement looks past the hole, so the test would fail if the placement were dropped.
        FilmBuffer unplaced = Render(moved with { Metric = moved.Metric with { Placement = Affine3.Identity } });
        int unplacedDiff = 0;
        for (int p = 0; p < a.Termination.Length; p++) if (a.Termination[p] != unplaced.Termination[p]) unplacedDiff++;
        output.WriteLine($"without the placement {unplacedDiff} pixels change termination");
        Assert.True(unplacedDiff > 100, $"only {unplacedDiff} pixels change when the placement is dropped");
    }

    private static FilmBuffer Render(SceneDescription s) => FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, new RenderStats());
}
