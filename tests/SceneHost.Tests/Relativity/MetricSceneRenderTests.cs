using System;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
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
    /// both make straight rays, so hits and sky directions agree to rounding. Measured worst channel difference 0 (7·10⁻⁹
    /// before the Tier-2 step-policy change; positions may differ by ~10⁻¹², amplified by shading normals); bound 10⁻⁶.
    /// A silhouette pixel whose ray grazes an edge within rounding could flip, but none does at this size.
    /// </summary>
    [Fact]
    public void MinkowskiGeodesicFrameEqualsTheFlatFrame()
    {
        // Shadow rays start at surfaces, which only Tier 0 does (docs/GEOMETRY.md, "Shadows"): compare the same lighting.
        SceneDescription s = Small(SceneLoading.Load(BundledScenes.Scene("default")), 96, 54) with { Fields = [] };
        s = s with { Render = s.Render with { Shadows = false } };
        SceneSnapshot snap = SnapshotBuilder.Build(s);
        FilmBuffer flat = FrameRenderer.Render(snap, new RenderOptions { Threads = 2 }, new RenderStats());
        var metric = new MetricDesc { Kind = MetricKind.Minkowski, EscapeRadius = 400, Tolerance = 1e-9 };
        FilmBuffer curved = FrameRenderer.Render(SnapshotBuilder.Build(s with { Metric = metric }), new RenderOptions { Threads = 2 }, new RenderStats());
        int differing = 0;
        double worst = 0;
        for (int i = 0; i < flat.Radiance.Length; i++)
        {
            double d = Math.Abs(flat.Radiance[i] - curved.Radiance[i]);
            if (d > 1e-5) differing++;
            worst = Math.Max(worst, d);
        }
        output.WriteLine($"{differing} of {flat.Radiance.Length} channels differ by > 1e-5; worst {worst:E2}");
        Assert.True(worst < 1e-6, $"{differing} channels differ by > 1e-5 (worst {worst})");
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
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, stats);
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

    /// <summary>
    /// On the spin axis exactly (θ = 0, where a Boyer–Lindquist camera is singular) the Kerr–Schild chart has no pole,
    /// and the image must be axisymmetric: Kerr is symmetric about its axis, so rotating the square film by 90° about
    /// its centre (pixel centres map onto pixel centres) maps the disk mask onto itself. A seam, ring or pole artefact
    /// would break this. Allowed: pixels whose ray grazes the disk's inner or outer edge to rounding (measured: 0).
    /// </summary>
    [Fact]
    public void OnAxisKerrCameraSeesAnAxisymmetricDisk()
    {
        SceneDescription s = SceneLoading.Load(BundledScenes.Scene("kerr-disk"));
        const int n = 48;
        var cam = s.Camera with
        {
            WorldFromCamera = LookAt(new Double3(0, 0, 60), Double3.Zero, new Double3(1, 0, 0)),
            FovYDegrees = 50, Width = n, Height = n,
        };
        s = s with { Camera = cam };
        var stats = new RenderStats();
        FilmBuffer film = FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, stats);
        Assert.Equal(0, stats.NumericalFailures);
        int disk = 0, asymmetric = 0;
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++)
            {
                bool hit = film.Termination[y * n + x] == (byte)TerminationCode.Hit;
                bool rotated = film.Termination[x * n + (n - 1 - y)] == (byte)TerminationCode.Hit; // (x, y) → (n−1−y, x)
                if (hit) disk++;
                if (hit != rotated) asymmetric++;
            }
        output.WriteLine($"on-axis disk pixels {disk}, asymmetric under 90° rotation {asymmetric}");
        Assert.True(disk > 200, $"only {disk} disk pixels");
        Assert.True(asymmetric <= 4, $"{asymmetric} of {disk} disk pixels break the axisymmetry");
    }

    /// <summary>Camera transform looking from <paramref name="eye"/> at <paramref name="target"/> (forward −Z, up +Y).</summary>
    private static Affine3 LookAt(Double3 eye, Double3 target, Double3 up)
    {
        Double3 back = (eye - target).Normalized();
        Double3 right = Double3.Cross(up, back).Normalized();
        var trueUp = Double3.Cross(back, right);
        return Affine3.FromColumns(right, trueUp, back, eye);
    }
}
