using System;
using System.Linq;
using XPrimeRay.RendererCore.CameraModel;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film;

/// <summary>The film's sampling in whole frames: filters, lens samples, adaptive stopping and camera models together.</summary>
public class FilmSamplingRenderTests(ITestOutputHelper output)
{
    private const int W = 40, H = 24;

    /// <summary>A ball in front of a uniform grey sky, lit from the side; optionally behind a Luneburg lens.</summary>
    private static SceneDescription Ball(CameraDesc camera, bool lens = false) => new()
    {
        Camera = camera,
        Fields = lens ? [new FieldSourceDesc { Path = "fields/lens", Curve = FieldCurveType.Luneburg, ROuter = 0.5, WorldFromLocal = Affine3.Translation(new Double3(0, 0, 1.5)) }] : [],
        Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, WorldFromLocal = Affine3.FromTrs(default, default, new Double3(0.6, 0.6, 0.6)) }],
        Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = new Double3(0.5, 0.5, 0.5) },
        Render = new RenderSettingsDesc { StepLength = 0.05, Seed = 3 },
    };

    private static CameraDesc Camera(int spp) => new()
    {
        WorldFromCamera = Affine3.Translation(new Double3(0, 0, 3)), FovYDegrees = 40, Width = W, Height = H, SamplesPerPixel = spp,
    };

    private static FilmBuffer Render(SceneDescription s, int threads, int rowsPerBand = 8) =>
        FrameRenderer.Render(SnapshotBuilder.Build(s), new RenderOptions { Threads = threads, RowsPerBand = rowsPerBand }, new RenderStats());

    [Theory]
    [InlineData(FilterKind.Gaussian, CameraModelKind.ThinLens)]
    [InlineData(FilterKind.Mitchell, CameraModelKind.FisheyeEquisolid)]
    [InlineData(FilterKind.Box, CameraModelKind.Orthographic)]
    public void FilteredAdaptiveFramesAreIndependentOfThreadsAndBands(FilterKind filter, CameraModelKind model)
    {
        CameraDesc camera = Camera(12) with
        {
            Model = model, Filter = new PixelFilter(filter, PixelFilter.DefaultRadius(filter)), Adaptive = new AdaptiveSampling(4, 0.02),
            FocusDistance = 2, Aperture = 0.2, ViewHeight = 2.5, FovYDegrees = model == CameraModelKind.FisheyeEquisolid ? 300 : 40,
        };
        SceneDescription s = Ball(camera, lens: true);
        FilmBuffer a = Render(s, threads: 1, rowsPerBand: 1);
        FilmBuffer b = Render(s, threads: 3, rowsPerBand: 5);
        Assert.Equal(a.RadianceSum, b.RadianceSum);
        Assert.Equal(a.SampleCount, b.SampleCount);
        Assert.Equal(a.Termination, b.Termination);
    }

    /// <summary>
    /// The stopping rule, against its statement: pixels that see only the uniform sky (zero variance) stop at minSamples;
    /// pixels on the ball's rim take more; and every pixel that stopped early holds a mean within 4 × max(target × mean,
    /// floor) of a 2048-sample reference. The stopping test uses the pixel's estimated standard error, so its actual error
    /// is a random variable of about that size: 4σ is exceeded with probability ~1e-4 per pixel under a normal law, and
    /// the test allows 1 % of the stopped rim pixels beyond it (heavier tails of a two-valued edge sample).
    /// </summary>
    [Fact]
    public void AdaptivePixelsStopAtTheirNoiseTarget()
    {
        const double Target = 0.02;
        CameraDesc camera = Camera(256) with { Adaptive = new AdaptiveSampling(8, Target) };
        FilmBuffer adaptive = Render(Ball(camera), threads: 2);
        FilmBuffer reference = Render(Ball(Camera(2048)), threads: 2);
        int skyPixels = 0, rimPixels = 0, stoppedRim = 0, beyond = 0;
        for (int p = 0; p < W * H; p++)
        {
            double a = FilmBuffer.Luminance(new Double3(adaptive.Radiance[3 * p], adaptive.Radiance[3 * p + 1], adaptive.Radiance[3 * p + 2]));
            double r = FilmBuffer.Luminance(new Double3(reference.Radiance[3 * p], reference.Radiance[3 * p + 1], reference.Radiance[3 * p + 2]));
            bool uniform = reference.Termination[p] == (byte)TerminationCode.Escaped && Math.Abs(r - 0.5) < 1e-6;
            if (uniform) { skyPixels++; Assert.Equal(8, adaptive.SampleCount[p]); continue; }
            if (adaptive.SampleCount[p] <= 8) continue; // the ball's smooth interior also converges at once
            rimPixels++;
            if (adaptive.SampleCount[p] == 256) continue;
            stoppedRim++;
            if (Math.Abs(a - r) > 4 * Math.Max(Target * Math.Abs(r), AdaptiveSampling.AbsoluteFloor)) beyond++;
        }
        double mean = adaptive.SampleCount.Average();
        output.WriteLine($"sky {skyPixels}, rim pixels sampled beyond the minimum {rimPixels} (stopped before the cap {stoppedRim}, beyond 4σ {beyond}); mean spp {mean:F1} of cap 256");
        Assert.True(skyPixels > W * H / 3 && rimPixels > 10 && stoppedRim > 5);
        Assert.True(beyond <= Math.Max(0, stoppedRim / 100), $"{beyond} of {stoppedRim} stopped rim pixels are off the reference by more than 4 × target");
        Assert.True(mean < 64, $"adaptive sampling spent {mean} samples per pixel on average");
    }

    [Fact]
    public void FisheyeCornersOutsideTheImageCircleAreBlackAndUntraced()
    {
        // Equidistant at fovY 180 on a 2:1 film: θ = 90° at 12 px from the centre, so θ = 180° (straight back) at 24 px;
        // the corners, up to 26.8 px out, lie beyond it and see nothing.
        CameraDesc camera = Camera(1) with { Model = CameraModelKind.FisheyeEquidistant, FovYDegrees = 180, Width = 48, Height = 24 };
        var stats = new RenderStats();
        FilmBuffer f = FrameRenderer.Render(SnapshotBuilder.Build(Ball(camera)), new RenderOptions { Threads = 2 }, stats);
        int none = f.Termination.Count(t => t == (byte)TerminationCode.NoRay);
        int expected = 0;
        for (int y = 0; y < 24; y++) for (int x = 0; x < 48; x++) if (Math.Pow(x + 0.5 - 24, 2) + Math.Pow(y + 0.5 - 12, 2) > 24 * 24) expected++;
        Assert.Equal(expected, none);
        Assert.Equal(48 * 24 - none, stats.Rays);
        Assert.Equal(0f, f.Radiance[0]);
    }
}
