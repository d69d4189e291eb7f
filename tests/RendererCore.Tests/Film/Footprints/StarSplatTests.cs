using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.RendererCore.Tests.Film.Footprints;

/// <summary>
/// Point stars in flat space against the conservation law they must obey: summed over the image, radiance × pixel
/// solid angle is the star's flux, wherever the star falls within its pixel. The pixel solid angle is the pinhole's
/// closed form cos³θ / f² (f the focal length in pixels), independent of the renderer's bundle.
/// </summary>
public class StarSplatTests(ITestOutputHelper output)
{
    private const int Width = 64, Height = 48;
    private const double FovY = 40;
    private static readonly Double3 Flux = new(2e-3, 1e-3, 5e-4);

    /// <summary>Recorded flux of a one-star sky seen by a camera turned by (<paramref name="yaw"/>, <paramref name="pitch"/>) degrees.</summary>
    private static Double3 RecordedFlux(Double3 star, double yaw, double pitch, bool footprints, int spp = 1)
    {
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(default, new Double3(pitch, yaw, 0), Double3.One), FovYDegrees = FovY,
                Width = Width, Height = Height, SamplesPerPixel = spp },
            Background = new BackgroundDesc { Kind = BackgroundKind.Stars, Color = default, Stars = [new StarDesc(star, Flux)] },
            Render = new RenderSettingsDesc { Footprints = footprints },
        };
        float[] radiance = FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, new RenderStats()).Radiance;
        double f = Height / 2.0 / Math.Tan(FovY * Math.PI / 360);
        Double3 sum = default;
        for (int y = 0; y < Height; y++)
        for (int x = 0; x < Width; x++)
        {
            double dx = x + 0.5 - Width / 2.0, dy = y + 0.5 - Height / 2.0;
            double cos = f / Math.Sqrt(f * f + dx * dx + dy * dy);
            int i = 3 * (y * Width + x);
            sum += new Double3(radiance[i], radiance[i + 1], radiance[i + 2]) * (cos * cos * cos / (f * f));
        }
        return sum;
    }

    private static double RelativeError(Double3 recorded) => (Double3.Mul(recorded, new Double3(1 / Flux.X, 1 / Flux.Y, 1 / Flux.Z)) - Double3.One).MaxAbsComponent();

    /// <summary>
    /// Stars at the centre, off-axis and near a corner, each under eight sub-pixel turns of the camera (eighths of a
    /// pixel in yaw, 0.7 of that in pitch). The tent's copies sum to 1 exactly and the forward bundle's O(h) errors
    /// cancel in the total (<see cref="RendererCore.Film.Footprints.RayBundle"/>); what is left is the film → sky map
    /// bending within the tent's 2-pixel support, which the footprint's linear map does not follow: the kernel is warped
    /// by the relative change of the Jacobian per pixel, ε ≈ 3 tan θ / f for a pinhole at θ off axis (f the focal length
    /// in pixels, 66 here), and its second derivative 3/f². Bound per star: ε/2 + 3/f² (the measured worst is ≈ ε/3;
    /// both shrink with resolution: at 1080p, f ≈ 1480 px, ε is 20 times smaller). Without footprints the same stars
    /// (Gaussian spots of σ = 0.0012 rad, a twelfth of a pixel) sparkle: their recorded flux swings by more than half
    /// as they move within a pixel.
    /// </summary>
    [Fact]
    public void StarFluxIsConservedAndStableUnderSubPixelShifts()
    {
        double pixel = FovY / Height, f = Height / 2.0 / Math.Tan(FovY * Math.PI / 360);
        Double3[] stars = [new(0, 0, -1), new(0.21, -0.13, -1), new(-0.4, 0.3, -1)];
        double spread = 0;
        foreach (Double3 star in stars)
        {
            double tan = Math.Sqrt(star.X * star.X + star.Y * star.Y) / -star.Z;
            double bound = 0.5 * (3 * tan / f) + 3 / (f * f), worst = 0, lo = double.MaxValue, hi = 0;
            for (int k = 0; k < 8; k++)
            {
                worst = Math.Max(worst, RelativeError(RecordedFlux(star, k * pixel / 8, k * pixel / 8 * 0.7, true)));
                double raw = RecordedFlux(star, k * pixel / 8, k * pixel / 8 * 0.7, false).X / Flux.X;
                lo = Math.Min(lo, raw); hi = Math.Max(hi, raw);
            }
            spread = Math.Max(spread, (hi - lo) / Math.Max(hi, 1e-30));
            output.WriteLine($"point star {star}: worst |recorded/F − 1| {worst:E2} over 8 sub-pixel shifts (bound {bound:E2}); unfiltered flux {lo:F3}–{hi:F3} F");
            Assert.True(worst < bound, $"star {star}: flux off by {worst:E2} (bound {bound:E2})");
        }
        Assert.True(spread > 0.5, $"the unfiltered spots should sparkle (swing {spread:P0}) — otherwise this test shows nothing");
    }

    /// <summary>
    /// With four jittered samples per pixel each sample splats at its own film point: the expectation is conserved and
    /// the R₂ points make the sum close to it. Bound 2e-2 relative: four stratified samples of the tent (a function
    /// with slope 1 per pixel) err by about one over the sample count's square root times the tent's variation within a
    /// pixel, a few per cent at worst; measured: see the output.
    /// </summary>
    [Fact]
    public void StarFluxIsConservedWithSeveralSamplesPerPixel()
    {
        double e = RelativeError(RecordedFlux(new Double3(0.21, -0.13, -1), 0.3, 0.1, true, spp: 4));
        output.WriteLine($"point star at 4 spp: |recorded/F − 1| {e:E2}");
        Assert.True(e < 2e-2, $"star flux at 4 spp off by {e:E2}");
    }
}
