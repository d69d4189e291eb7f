using System;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Film.Relativistic;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>Whole frames of metric scenes: loading, the flat limit against Tier 0, and a near-polar Kerr camera.</summary>
public class MetricSceneRenderTests(ITestOutputHelper output)
{
    private static SceneDescription Small(SceneDescription s, int w, int h) => s with { Camera = s.Camera with { Width = w, Height = h } };

    [Fact]
    public void BundledKerrDiskSceneLoadsItsMetric()
    {
        SceneDescription s = SceneLoading.Load(BundledScenes.Scene("kerr-disk"));
        Assert.NotNull(s.Metric);
        Assert.Equal(MetricKind.Kerr, s.Metric!.Kind);
        Assert.Equal(0.9, s.Metric.Spin);
        Assert.Equal(6, s.Metric.Disk!.InnerRadius);
        Assert.Equal(20, s.Metric.Disk.OuterRadius);
    }

    /// <summary>
    /// Minkowski through the geodesic path (static tetrad = identity frame) against the Tier-0 flat path (no fields):
    /// both make straight rays, so hits and sky directions agree to rounding; only silhouette pixels whose ray grazes an
    /// edge within rounding may differ, and there are none at this size in practice (allowed: 0.5 % of pixels).
    /// </summary>
    [Fact]
    public void MinkowskiGeodesicFrameEqualsTheFlatFrame()
    {
        SceneDescription s = Small(SceneLoading.Load(BundledScenes.Scene("default")), 96, 54) with { Fields = [] };
        SceneSnapshot snap = SnapshotBuilder.Build(s);
        FilmBuffer flat = FrameRenderer.Render(snap, new RenderOptions { Threads = 2 }, new RenderStats());
        var metric = new MetricDesc { Kind = MetricKind.Minkowski, EscapeRadius = 400, Tolerance = 1e-9 };
        FilmBuffer curved = RelativisticFrameRenderer.Render(snap, metric, new RenderOptions { Threads = 2 }, new RenderStats());
        int differing = 0;
        double worst = 0;
        for (int i = 0; i < flat.Radiance.Length; i++)
        {
            double d = Math.Abs(flat.Radiance[i] - curved.Radiance[i]);
            if (d > 1e-5) differing++;
            worst = Math.Max(worst, d);
        }
        output.WriteLine($"{differing} of {flat.Radiance.Length} channels differ by > 1e-5; worst {worst:E2}");
        Assert.True(differing <= flat.Radiance.Length / 200, $"{differing} channels differ (worst {worst})");
        Assert.Equal(flat.Termination, curved.Termination);
    }

    /// <summary>
    /// A camera 0.5° from the Kerr spin axis (where Boyer–Lindquist cameras break) over the disk: no NaN, no failed or
    /// abandoned ray, and the face-on disk's image is symmetric left/right to within the 0.5° tilt (counts within 5 %).
    /// </summary>
    [Fact]
    public void NearPolarKerrCameraRendersWithoutArtefacts()
    {
        SceneDescription s = SceneLoading.Load(BundledScenes.Scene("kerr-disk"));
        double th = 0.5 * Math.PI / 180;
        var cam = s.Camera with
        {
            WorldFromCamera = LookAt(new Double3(60 * Math.Sin(th), 0, 60 * Math.Cos(th)), Double3.Zero, new Double3(1, 0, 0)),
            FovYDegrees = 50, Width = 48, Height = 48,
        };
        s = s with { Camera = cam };
        var stats = new RenderStats();
        FilmBuffer film = RelativisticFrameRenderer.Render(SnapshotBuilder.Build(s), s.Metric!, new RenderOptions { Threads = 2 }, stats);
        Assert.All(film.Radiance, v => Assert.True(float.IsFinite(v)));
        Assert.Equal(0, stats.NumericalFailures);
        Assert.Equal(0, stats.MaxStepsReached);
        int left = 0, right = 0;
        for (int y = 0; y < 48; y++)
            for (int x = 0; x < 48; x++)
                if (film.Termination[y * 48 + x] == (byte)TerminationCode.Hit) { if (x < 24) left++; else right++; }
        output.WriteLine($"disk pixels left {left}, right {right}; horizon {film.Termination.Count(t => t == (byte)TerminationCode.Horizon)}");
        Assert.True(left > 100 && Math.Abs(left - right) <= 0.05 * left, $"left {left}, right {right}");
    }

    /// <summary>Camera transform looking from <paramref name="eye"/> at <paramref name="target"/> (forward −Z, up +Y).</summary>
    private static Affine3 LookAt(Double3 eye, Double3 target, Double3 up)
    {
        Double3 back = (eye - target).Normalized();
        Double3 right = Double3.Cross(up, back).Normalized();
        Double3 trueUp = Double3.Cross(back, right);
        return Affine3.FromColumns(right, trueUp, back, eye);
    }
}
