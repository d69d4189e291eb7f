using System;
using System.IO;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>Camera models in curved spacetime: each film ray goes through the observer tetrad at its own start point.</summary>
public class CameraModelMetricTests(ITestOutputHelper output)
{
    private static FilmBuffer Render(string json)
    {
        string dir = Path.Combine(Path.GetTempPath(), "xprimeray-camera-metric-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(dir);
        SceneDescription s;
        try
        {
            File.WriteAllText(Path.Combine(dir, "scene.json"), json);
            s = SceneLoading.Load(Path.Combine(dir, "scene.json"));
        }
        finally { Directory.Delete(dir, true); }
        return FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = 2 }, new RenderStats());
    }

    private static int HorizonPixels(FilmBuffer f, int row)
    {
        int n = 0;
        for (int x = 0; x < f.Width; x++) if (f.Termination[row * f.Width + x] == (byte)TerminationCode.Horizon) n++;
        return n;
    }

    /// <summary>
    /// A 360° view from a static observer at r = 10 M of Schwarzschild: along the film's equator (the great circle through
    /// the hole) the shadow spans longitudes |φ| &lt; α with Synge's sin α = (3√3 M/r)√(1 − 2M/r) (α = 27.69°). Pixel
    /// centres sit every 0.5°, so the count of horizon pixels is predicted exactly; the edge pixels' centres lie 0.12° and
    /// 0.38° from α here, far more than DOPRI5 at 1e-9 moves a ray, so the tolerance is 0 pixels.
    /// </summary>
    [Fact]
    public void EquirectangularShadowOfSchwarzschildHasSyngesRadius()
    {
        const int W = 720;
        FilmBuffer f = Render($$"""
            {
              "format": "xprimeray-scene/1",
              "camera": { "model": "equirectangular", "position": [-10, 0, 0], "lookAt": [0, 0, 0], "up": [0, 0, 1], "resolution": [{{W}}, 3] },
              "background": { "type": "solid", "color": [1, 1, 1] },
              "metric": { "type": "Schwarzschild", "mass": 1, "tolerance": 1e-9, "escapeRadius": 100, "observer": { "kind": "static" } }
            }
            """);
        double alpha = Math.Asin(3 * Math.Sqrt(3) / 10 * Math.Sqrt(1 - 2.0 / 10));
        int expected = 0;
        for (int i = 0; i < W; i++) if (Math.Abs(2 * Math.PI * ((i + 0.5) / W - 0.5)) < alpha) expected++;
        int measured = HorizonPixels(f, 1);
        output.WriteLine($"Synge α = {alpha * 180 / Math.PI:F3}°: {expected} pixels predicted, {measured} measured");
        Assert.Equal(expected, measured);
    }

    /// <summary>
    /// Orthographic rays from a window at 1000 M, each launched by the static observer at its own start: a ray at offset d
    /// from the axis has impact parameter b = d/√(1 − 2M/r), so the shadow's half-width is d_c = 3√3 M √(1 − 2M/r)
    /// (5.1910 M). The window's pixels are 0.0796 M apart; the tetrad at an off-axis start differs from the radial frame by
    /// O(M/r) = 1e-3 in angle, which moves d_c by ~5e-3 M, so the count may differ by at most one pixel per edge.
    /// </summary>
    [Fact]
    public void OrthographicShadowOfSchwarzschildHasTheCriticalImpactParameter()
    {
        const int W = 201;
        const double Span = 16;
        FilmBuffer f = Render($$"""
            {
              "format": "xprimeray-scene/1",
              "camera": { "model": "orthographic", "viewHeight": {{Span * 3 / W}}, "position": [-1000, 0, 0], "lookAt": [0, 0, 0], "up": [0, 0, 1], "resolution": [{{W}}, 3] },
              "background": { "type": "solid", "color": [1, 1, 1] },
              "metric": { "type": "Schwarzschild", "mass": 1, "tolerance": 1e-9, "escapeRadius": 2000, "observer": { "kind": "static" } }
            }
            """);
        double dc = 3 * Math.Sqrt(3) * Math.Sqrt(1 - 2.0 / 1000);
        int expected = 0;
        for (int i = 0; i < W; i++) if (Math.Abs((i + 0.5 - W / 2.0) * Span / W) < dc) expected++;
        int measured = HorizonPixels(f, 1);
        output.WriteLine($"d_c = {dc:F4} M: {expected} pixels predicted, {measured} measured");
        Assert.InRange(measured, expected - 2, expected + 2);
    }
}
