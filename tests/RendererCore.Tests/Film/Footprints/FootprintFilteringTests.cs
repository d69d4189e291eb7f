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
/// Footprint-filtered lookups against a heavily supersampled reference: one sample per pixel with ray footprints must
/// come close to the box-filtered pixel the reference's 256 stratified point samples measure, and much closer than one
/// unfiltered sample, which aliases.
/// </summary>
public class FootprintFilteringTests(ITestOutputHelper output)
{
    private const int Width = 64, Height = 48, ReferenceSpp = 256;

    private static float[] Render(SceneDescription scene, int spp, bool footprints)
    {
        scene = scene with
        {
            Camera = scene.Camera with { SamplesPerPixel = spp },
            Render = scene.Render with { Footprints = footprints },
        };
        return FrameRenderer.Render(SnapshotBuilder.Build(scene), new RenderOptions { Threads = 2 }, new RenderStats()).Radiance;
    }

    /// <summary>Root-mean-square difference over all channels of all pixels.</summary>
    private static double Rms(float[] a, float[] b)
    {
        double sum = 0;
        for (int i = 0; i < a.Length; i++) sum += (a[i] - (double)b[i]) * (a[i] - (double)b[i]);
        return Math.Sqrt(sum / a.Length);
    }

    private (double Filtered, double Unfiltered) Errors(SceneDescription scene, string what)
    {
        float[] reference = Render(scene, ReferenceSpp, false), filtered = Render(scene, 1, true), raw = Render(scene, 1, false);
        double f = Rms(filtered, reference), u = Rms(raw, reference);
        output.WriteLine($"{what}: RMS vs {ReferenceSpp}-spp box reference — 1 spp filtered {f:F4}, 1 spp unfiltered {u:F4} (ratio {u / f:F1})");
        return (f, u);
    }

    /// <summary>
    /// A checkered floor (cells 0.25 wide, albedos 0.9 and 0.1) seen from 1 unit up out to the horizon: near the camera a
    /// cell spans many pixels, far away many cells share a pixel. Bound 0.025 RMS (radiance of order 0.5): the checker's
    /// mean over the footprint box is exact (<see cref="RendererCore.Film.Footprints.FilteredChecker"/>), so the residual
    /// is the footprint's: the bundle's box is the first-order (parallelogram) image of the pixel, from forward
    /// differences, while perspective makes the pixel's floor patch a trapezoid whose far half is longer (±17 % in depth
    /// across a pixel 10° below the horizon); where cells are about a pixel wide that shifts single pixels by up to 0.05
    /// (measured against a 64 × 64 brute-force average of one pixel: 0.305 vs 0.287, 0.674 vs 0.627). The
    /// reference's own error (256 R₂ points per pixel) is part of that residual. Measured: 0.0141 filtered against 0.2456
    /// unfiltered (0.0351 while the box's second edge was sampled at 4 lines per cell instead of cut at its jumps).
    /// </summary>
    [Fact]
    public void FilteredCheckerFloorMatchesTheSupersampledReference()
    {
        var floor = new MaterialDesc { Name = "floor", BaseColor = new Double3(0.9, 0.9, 0.9), CheckerColor = new Double3(0.1, 0.1, 0.1), CheckerScale = 0.25 };
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(new Double3(0.1, 1, 4), new Double3(-8, 0, 0), Double3.One), FovYDegrees = 40, Width = Width, Height = Height },
            Primitives = [new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 1 }],
            Materials = [new MaterialDesc(), floor],
            Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = default },
            Render = new RenderSettingsDesc { Shadows = false },
        };
        (double filtered, double unfiltered) = Errors(scene, "checker floor");
        Assert.True(filtered < 0.025, $"filtered checker RMS {filtered:F4} ≥ 0.025");
        Assert.True(unfiltered > 4 * filtered, $"filtering gained too little: {unfiltered:F4} unfiltered vs {filtered:F4}");
    }

    /// <summary>
    /// A checkered floor (cells 0.12, about a pixel) seen through a tilted glass slab (n = 1.5, 0.1 thick, both faces
    /// refracting) and in a tilted mirror, 32 × 24: what those pixels show comes through spawned rays, whose footprint is
    /// the camera bundle followed through the same turns. RMS against the 256-spp reference over the pixels whose first
    /// hit is the slab or the mirror and whose four neighbours' is too (silhouettes mix objects in the reference, which no
    /// footprint does). Bound 0.05, set from the measurement, not derived: slab 0.0413 (unfiltered 0.2320), mirror 0.0404
    /// (0.3281), while the floor seen directly in the same frame gets 0.0126 (0.4147). The spawned views see the floor
    /// farther off and more obliquely, where cells are a pixel wide and the first-order parallelogram errs most (the floor
    /// test's single pixels there: ≤ 0.05); that this accounts for all of the 3× is not established. Before spawned rays
    /// carried footprints their pixels were the unfiltered values. Unfiltered must stay ≥ 3× worse.
    /// </summary>
    [Fact]
    public void CheckerSeenThroughGlassAndInAMirrorMatchesTheSupersampledReference()
    {
        var floor = new MaterialDesc { Name = "floor", BaseColor = new Double3(0.9, 0.9, 0.9), CheckerColor = new Double3(0.1, 0.1, 0.1), CheckerScale = 0.12 };
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(new Double3(0.05, 2.2, 4.2), new Double3(-32, 0, 0), Double3.One), FovYDegrees = 40, Width = 32, Height = 24 },
            Primitives =
            [
                new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 1 },
                new PrimitiveDesc { Path = "objects/slab", Kind = PrimitiveKind.Box, MaterialIndex = 2,
                    WorldFromLocal = Affine3.FromTrs(new Double3(-0.55, 0.5, 2.6), new Double3(10, 25, 0), new Double3(1.0, 1.2, 0.1)) },
                new PrimitiveDesc { Path = "objects/mirror", Kind = PrimitiveKind.Box, MaterialIndex = 3,
                    WorldFromLocal = Affine3.FromTrs(new Double3(0.6, 0.5, 2.4), new Double3(-20, -30, 0), new Double3(0.9, 1.2, 0.05)) },
            ],
            Materials = [new MaterialDesc(), floor, new MaterialDesc { Name = "glass", Kind = MaterialKind.Dielectric, Ior = 1.5 },
                new MaterialDesc { Name = "mirror", Kind = MaterialKind.Mirror }],
            Background = new BackgroundDesc { Kind = BackgroundKind.Solid, Color = default },
            Render = new RenderSettingsDesc { Shadows = false },
        };
        FilmBuffer Frame(int spp, bool footprints) => FrameRenderer.Render(SnapshotBuilder.Build(scene with
        {
            Camera = scene.Camera with { SamplesPerPixel = spp },
            Render = scene.Render with { Footprints = footprints },
        }), new RenderOptions { Threads = 2 }, new RenderStats());
        FilmBuffer reference = Frame(ReferenceSpp, false), filtered = Frame(1, true), raw = Frame(1, false);
        double[] f = new double[3], u = new double[3];
        int[] n = new int[3];
        for (int p = 0; p < filtered.InstanceId.Length; p++)
        {
            int k = filtered.InstanceId[p]; // 0: the floor seen directly, 1: through the slab, 2: in the mirror
            if (k is < 0 or > 2 || !Inside(p)) continue;
            n[k]++;
            for (int c = 0; c < 3; c++)
            {
                f[k] += Math.Pow(filtered.Radiance[3 * p + c] - (double)reference.Radiance[3 * p + c], 2);
                u[k] += Math.Pow(raw.Radiance[3 * p + c] - (double)reference.Radiance[3 * p + c], 2);
            }
        }
        string[] names = ["the floor seen directly", "through the slab", "in the mirror"];
        for (int k = 0; k < 3; k++)
        {
            Assert.True(n[k] > 40, $"only {n[k]} pixels: {names[k]}");
            double rf = Math.Sqrt(f[k] / (3 * n[k])), ru = Math.Sqrt(u[k] / (3 * n[k]));
            output.WriteLine($"{names[k]} ({n[k]} pixels): RMS vs {ReferenceSpp} spp — filtered {rf:F4}, unfiltered {ru:F4}");
        }
        for (int k = 1; k < 3; k++)
        {
            double rf = Math.Sqrt(f[k] / (3 * n[k])), ru = Math.Sqrt(u[k] / (3 * n[k]));
            Assert.True(rf < 0.05, $"{names[k]}: filtered RMS {rf:F4} ≥ 0.05");
            Assert.True(ru > 3 * rf, $"filtering gained too little: {ru:F4} unfiltered vs {rf:F4}");
        }

        // A pixel whose four neighbours see the same object (silhouettes mix objects in the reference, which no footprint does).
        bool Inside(int p)
        {
            int x = p % 32, y = p / 32, id = filtered.InstanceId[p];
            return x > 0 && x < 31 && y > 0 && y < 23 && filtered.InstanceId[p - 1] == id && filtered.InstanceId[p + 1] == id
                && filtered.InstanceId[p - 32] == id && filtered.InstanceId[p + 32] == id;
        }
    }

    /// <summary>An equirect sky of 2-texel checker cells, 512 × 256 texels (values 0.1 and 0.9, blue at half).</summary>
    private static BackgroundDesc CheckerSky()
    {
        const int w = 512, h = 256;
        float[] pixels = new float[3 * w * h];
        for (int y = 0; y < h; y++)
        for (int x = 0; x < w; x++)
        {
            float v = ((x / 2 + y / 2) & 1) == 0 ? 0.9f : 0.1f;
            pixels[3 * (y * w + x)] = v; pixels[3 * (y * w + x) + 1] = v; pixels[3 * (y * w + x) + 2] = 0.5f * v;
        }
        return new BackgroundDesc { Kind = BackgroundKind.Equirect, ImagePixels = pixels, ImageWidth = w, ImageHeight = h };
    }

    /// <summary>
    /// The equirect checker sky of the test below seen in a tilted mirror filling most of a 32 × 24 frame: the sky's
    /// footprint at the end of a spawned ray is the camera bundle reflected at each neighbour's own hit. RMS over the
    /// pixels whose first hit and four neighbours' are the mirror, against the 256-spp reference. Bound 0.03, the direct
    /// view's (a flat mirror shows the same sky as a turned camera); unfiltered ≥ 3× worse. Measured: 0.0146 over 488
    /// pixels, unfiltered 0.2184 (before spawned rays carried footprints, the filtered frame's mirror read the unfiltered sky).
    /// </summary>
    [Fact]
    public void SkySeenInAMirrorMatchesTheSupersampledReference()
    {
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(new Double3(0, 0, 3), default, Double3.One), FovYDegrees = 50, Width = 32, Height = 24 },
            Primitives = [new PrimitiveDesc { Path = "objects/mirror", Kind = PrimitiveKind.Box, MaterialIndex = 1,
                WorldFromLocal = Affine3.FromTrs(default, new Double3(-15, 25, 0), new Double3(3, 3, 0.05)) }],
            Materials = [new MaterialDesc(), new MaterialDesc { Name = "mirror", Kind = MaterialKind.Mirror, BaseColor = Double3.One }],
            Background = CheckerSky(),
            Render = new RenderSettingsDesc { Shadows = false },
        };
        FilmBuffer Frame(int spp, bool footprints) => FrameRenderer.Render(SnapshotBuilder.Build(scene with
        {
            Camera = scene.Camera with { SamplesPerPixel = spp },
            Render = scene.Render with { Footprints = footprints },
        }), new RenderOptions { Threads = 2 }, new RenderStats());
        FilmBuffer reference = Frame(ReferenceSpp, false), filtered = Frame(1, true), raw = Frame(1, false);
        double f = 0, u = 0;
        int n = 0;
        for (int p = 0; p < filtered.InstanceId.Length; p++)
        {
            int x = p % 32, y = p / 32;
            if (x == 0 || x == 31 || y == 0 || y == 23) continue;
            if (filtered.InstanceId[p] != 0 || filtered.InstanceId[p - 1] != 0 || filtered.InstanceId[p + 1] != 0
                || filtered.InstanceId[p - 32] != 0 || filtered.InstanceId[p + 32] != 0) continue;
            n++;
            for (int c = 0; c < 3; c++)
            {
                f += Math.Pow(filtered.Radiance[3 * p + c] - (double)reference.Radiance[3 * p + c], 2);
                u += Math.Pow(raw.Radiance[3 * p + c] - (double)reference.Radiance[3 * p + c], 2);
            }
        }
        Assert.True(n > 200, $"only {n} pixels see the mirror");
        double rf = Math.Sqrt(f / (3 * n)), ru = Math.Sqrt(u / (3 * n));
        output.WriteLine($"sky in the mirror ({n} pixels): RMS vs {ReferenceSpp} spp — filtered {rf:F4}, unfiltered {ru:F4}");
        Assert.True(rf < 0.03, $"filtered RMS {rf:F4} ≥ 0.03");
        Assert.True(ru > 3 * rf, $"filtering gained too little: {ru:F4} unfiltered vs {rf:F4}");
    }

    /// <summary>
    /// An equirect sky of 2-texel checker cells (512 × 256 texels, 1.8 texels per pixel at the horizon: the pattern's
    /// period is 2.2 pixels, just above Nyquist, where one point sample per pixel aliases into coarse moiré). Bound 0.03
    /// RMS (values 0.05 to 0.9): the pyramid's trilinear tent is wider than the pixel's box by up to a texel, which keeps
    /// some of the box average's residual contrast out. Measured: 0.0129 filtered against 0.1195 unfiltered.
    /// </summary>
    [Fact]
    public void FilteredEquirectSkyMatchesTheSupersampledReference()
    {
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(default, new Double3(10, 20, 0), Double3.One), FovYDegrees = 60, Width = Width, Height = Height },
            Background = CheckerSky(),
        };
        (double filtered, double unfiltered) = Errors(scene, "equirect sky");
        Assert.True(filtered < 0.03, $"filtered sky RMS {filtered:F4} ≥ 0.03");
        Assert.True(unfiltered > 4 * filtered, $"filtering gained too little: {unfiltered:F4} unfiltered vs {filtered:F4}");
    }

    /// <summary>
    /// The celestial grid with lines a fifth of a pixel wide (0.24° lines every 5°, 1.25° pixels): one point sample per
    /// pixel catches a line or misses it. Bound 0.015 RMS (grid colour ≤ 0.6 over a dark sky; lines cover ~6 % of the
    /// image): the lines' profile is averaged exactly over the footprint parallelogram's projection across them, so what
    /// is left is the first-order footprint (forward differences, a parallelogram for the pixel) and the crossings, where
    /// the two families combine by the larger of their means rather than the mean of the larger. Measured: 0.0100
    /// filtered against 0.0755 unfiltered.
    /// </summary>
    [Fact]
    public void FilteredCelestialGridMatchesTheSupersampledReference()
    {
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(default, new Double3(25, 10, 0), Double3.One), FovYDegrees = 60, Width = Width, Height = Height },
            Background = new BackgroundDesc { Kind = BackgroundKind.Celestial, GridSpacingDegrees = 5, StarDensity = 0 },
        };
        (double filtered, double unfiltered) = Errors(scene, "celestial grid");
        Assert.True(filtered < 0.015, $"filtered grid RMS {filtered:F4} ≥ 0.015");
        Assert.True(unfiltered > 4 * filtered, $"filtering gained too little: {unfiltered:F4} unfiltered vs {filtered:F4}");
    }

    /// <summary>
    /// A sample's bundle depends only on its film point, so footprints keep renders identical at any thread count and
    /// band size: a checker floor under a starry celestial sky at 1 and 3 threads, bit for bit.
    /// </summary>
    [Fact]
    public void FootprintRendersAreIdenticalAtAnyThreadCount()
    {
        var floor = new MaterialDesc { Name = "floor", CheckerColor = new Double3(0.1, 0.1, 0.1), CheckerScale = 0.25 };
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.FromTrs(new Double3(0, 1, 4), new Double3(-3, 0, 0), Double3.One), FovYDegrees = 50, Width = 40, Height = 30, SamplesPerPixel = 2 },
            Primitives = [new PrimitiveDesc { Path = "objects/floor", Kind = PrimitiveKind.Plane, MaterialIndex = 1 }],
            Materials = [new MaterialDesc(), floor],
            Background = new BackgroundDesc { Kind = BackgroundKind.Celestial, StarDensity = 5000 },
        };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        float[] one = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 1, RowsPerBand = 30 }, new RenderStats()).Radiance;
        float[] three = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 3, RowsPerBand = 4 }, new RenderStats()).Radiance;
        Assert.Equal(one, three);
    }
    /// <summary>
    /// At one sample per pixel a sky bundle takes its first neighbours from the rays of the pixel on the left and the pixel
    /// below where those escaped (SkyNeighbour), instead of tracing them; a band's rows are shaded in runs, and a run's
    /// bottom row traces the neighbours below it. Oracle: the same frame with one row per band (every y neighbour traced,
    /// none taken from a row) and at 1 and 3 threads, bit for bit — through a Luneburg lens (curved, integrated rays), past
    /// a ball (neighbours whose pixel hit it are traced) and under a starry sky.
    /// </summary>
    [Fact]
    public void SkyNeighboursTakenFromAdjacentPixelsGiveTheTracedNeighboursImage()
    {
        var scene = new SceneDescription
        {
            Camera = new CameraDesc { WorldFromCamera = Affine3.Translation(new Double3(0.2, 0.1, 4)), FovYDegrees = 40, Width = 36, Height = 27 },
            Fields = [new FieldSourceDesc { Path = "fields/lens", Curve = RendererCore.Fields.FieldCurveType.Luneburg, ROuter = 1 }],
            Primitives = [new PrimitiveDesc { Path = "objects/ball", Kind = PrimitiveKind.Sphere, MaterialIndex = 0, WorldFromLocal = Affine3.FromTrs(new Double3(1.3, -0.6, 0), Double3.Zero, new Double3(0.4, 0.4, 0.4)) }],
            Materials = [new MaterialDesc()],
            Background = new BackgroundDesc { Kind = BackgroundKind.Celestial, StarDensity = 20000, GridSpacingDegrees = 10 },
            Render = new RenderSettingsDesc { Integrator = RendererCore.Integrators.IntegratorKind.DOPRI5, Tolerance = 1e-8 },
        };
        SceneSnapshot snapshot = SnapshotBuilder.Build(scene);
        float[] runs = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 1, RowsPerBand = 27 }, new RenderStats()).Radiance;
        float[] traced = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 1, RowsPerBand = 1 }, new RenderStats()).Radiance;
        float[] three = FrameRenderer.Render(snapshot, new RenderOptions { Threads = 3, RowsPerBand = 5 }, new RenderStats()).Radiance;
        Assert.Equal(traced, runs);
        Assert.Equal(traced, three);
    }
}
