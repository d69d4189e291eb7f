using System;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Relativity;

/// <summary>
/// Ray footprints through the wormhole atlas: the bundled scene's checkered floors — seen directly, squeezed into rings
/// by rays that wind round the first mouth, and the desert's seen through it — filtered at 1 spp against a 64-spp
/// box-filtered reference (brute force), beside the same 1 spp image with footprints off.
/// </summary>
public class AtlasFootprintTests(ITestOutputHelper output)
{
    private const int Width = 96, Height = 54, ReferenceSpp = 64;

    private static float[] Render(SceneDescription scene, int spp, bool footprints) => FrameRenderer.Render(SnapshotBuilder.Build(scene with
    {
        Camera = scene.Camera with { Width = Width, Height = Height, SamplesPerPixel = spp },
        Render = scene.Render with { Footprints = footprints },
    }), new RenderOptions { Threads = 2 }, new RenderStats()).Radiance;

    /// <summary>RMS over all channels of the pixels in columns x0 … x1 − 1 and rows y0 … y1 − 1.</summary>
    private static double Rms(float[] a, float[] b, int x0, int x1, int y0, int y1)
    {
        double sum = 0;
        int n = 0;
        for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
        for (int c = 0; c < 3; c++)
        {
            int i = 3 * (y * Width + x) + c;
            sum += (a[i] - (double)b[i]) * (a[i] - (double)b[i]);
            n++;
        }
        return Math.Sqrt(sum / n);
    }

    [Fact]
    public void FloorsSeenThroughAndAroundAMouthAreFilteredByTheirFootprint()
    {
        SceneDescription scene = SceneLoading.Load(BundledScenes.Scene("wormhole-atlas"));
        float[] reference = Render(scene, ReferenceSpp, false), filtered = Render(scene, 1, true), raw = Render(scene, 1, false);
        // The whole frame, and the mouth's neighbourhood (the middle third of the columns, the middle 70 % of the rows:
        // the lensed rings and the universes behind the throat).
        double f = Rms(filtered, reference, 0, Width, 0, Height), u = Rms(raw, reference, 0, Width, 0, Height);
        double fm = Rms(filtered, reference, Width / 3, 2 * Width / 3, 8, Height - 8), um = Rms(raw, reference, Width / 3, 2 * Width / 3, 8, Height - 8);
        output.WriteLine($"RMS vs {ReferenceSpp} spp: frame filtered {f:F4}, unfiltered {u:F4}; mouth filtered {fm:F4}, unfiltered {um:F4}");
        // The reference's own noise at 64 spp is ≈ 1/8 of a 1-spp image's aliasing. Measured: frame 0.0568 vs 0.1906
        // (0.30), mouth 0.1032 vs 0.2065 (0.50). The mouth keeps more: at the critical curve neighbouring rays part into
        // different universes, where no footprint exists and the centre is looked up. Bounds: 0.5 and 0.6 of unfiltered.
        Assert.True(f < 0.5 * u, $"frame: filtered {f:F4} vs unfiltered {u:F4}");
        Assert.True(fm < 0.6 * um, $"mouth: filtered {fm:F4} vs unfiltered {um:F4}");
    }
}
