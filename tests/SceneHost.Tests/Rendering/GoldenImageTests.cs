using System;
using System.Collections.Generic;
using System.Diagnostics;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Rendering;

/// <summary>
/// Every bundled scene, rendered small at 1 spp, against a committed golden PNG in tests/SceneHost.Tests/Golden/.
/// </summary>
/// <remarks>
/// To regenerate after an intended change to the renderer or a scene, run
/// <c>XPRIMERAY_UPDATE_GOLDEN=1 dotnet test tests/SceneHost.Tests --filter "FullyQualifiedName~GoldenImage"</c>,
/// LOOK at the new images, and commit them. In that mode the tests write the goldens into the source tree instead of
/// comparing (and pass). A failed comparison saves the new render under the system temp folder and names it.
/// </remarks>
public class GoldenImageTests
{
    public const string UpdateVariable = "XPRIMERAY_UPDATE_GOLDEN";
    private const int Width = 128, Height = 72;


    // Tolerances. The render is deterministic on one machine (DeterminismTests prove it bit for bit), but not across
    // machines: Math.Sin/Exp/Pow/Sqrt come from the platform's libm, the JIT may fuse multiply-adds or vectorise
    // differently per CPU, and rays that graze a silhouette, a checker edge, a star or a lens rim can flip to the other
    // side on the last bit, moving whole pixels by a lot. Such flips are rare and isolated, so a few pixels may differ
    // strongly (≤ 0.5 % over 8/255 — 46 of 9 216 pixels at 128×72), while the image as a whole must stay within 1/255 mean absolute
    // difference — far below what any real change to transport, shading or tone mapping produces (a one-step change
    // of exposure or a shifted lens moves the mean by several units).
    internal const int PixelThreshold = 8;
    internal const double MaxFractionOver = 0.005;
    internal const double MaxMeanAbsDiff = 1.0;

    private readonly ITestOutputHelper _log;

    public GoldenImageTests(ITestOutputHelper log) { _log = log; }

    public static IEnumerable<object[]> Scenes() => BundledScenes.Names().Select(n => new object[] { n });

    private static bool Updating => Environment.GetEnvironmentVariable(UpdateVariable) == "1";

    [Theory]
    [MemberData(nameof(Scenes))]
    public void SceneMatchesGolden(string scene)
    {
        const int width = Width, height = Height;
        using var dir = new TempDirectory();
        string png = dir.File(scene + ".png");
        var clock = Stopwatch.StartNew();
        HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = BundledScenes.Scene(scene), OutputPng = png, Width = width, Height = height, SamplesPerPixel = 1,
        });
        _log.WriteLine($"{scene}: rendered {width}x{height} in {clock.ElapsedMilliseconds} ms");

        if (Updating)
        {
            string target = SceneFileTestSupport.RepositoryFile(Path.Combine("tests", "SceneHost.Tests", "Golden", scene + ".png"));
            Directory.CreateDirectory(Path.GetDirectoryName(target)!);
            File.Copy(png, target, overwrite: true);
            _log.WriteLine($"{scene}: golden written to {target}");
            return;
        }

        string golden = Path.Combine(AppContext.BaseDirectory, "Golden", scene + ".png");
        Assert.True(File.Exists(golden), $"no golden image for scene '{scene}' ({golden}); generate it with {UpdateVariable}=1 (see the class remarks)");
        PngImage expected = PngImage.Load(golden), actual = PngImage.Load(png);
        Assert.Equal((width, height), (expected.Width, expected.Height));
        var diff = ImageDiff.Compare(expected, actual, PixelThreshold);
        _log.WriteLine($"{scene}: {diff}");
        if (diff.FractionOverThreshold > MaxFractionOver || diff.MeanAbsDiff >= MaxMeanAbsDiff)
        {
            string kept = Path.Combine(Path.GetTempPath(), "xprimeray-golden-failures", scene + ".png");
            Directory.CreateDirectory(Path.GetDirectoryName(kept)!);
            File.Copy(png, kept, overwrite: true);
            Assert.Fail($"{scene} differs from its golden: {diff}. New render kept at {kept}; if the change is intended, " +
                $"regenerate with {UpdateVariable}=1 and look at the images before committing.");
        }
    }

    [Fact]
    public void EveryGoldenBelongsToABundledScene()
    {
        if (Updating) return;
        string folder = Path.Combine(AppContext.BaseDirectory, "Golden");
        string[] goldens = Directory.Exists(folder) ? Directory.GetFiles(folder, "*.png").Select(f => Path.GetFileNameWithoutExtension(f)!).ToArray() : [];
        Assert.Empty(goldens.Except(BundledScenes.Names()));
    }

    [Fact]
    public void ToleranceDetectsARealChange()
    {
        // The metric must not be so loose that it passes anything: a uniform shift by 2/255 (a barely visible
        // exposure change) fails on the mean, and a blob of 1 % of the pixels changed strongly fails on the count.
        var rng = new Random(3);
        byte[] baseline = new byte[Width * Height * 3];
        rng.NextBytes(baseline);
        for (int i = 0; i < baseline.Length; i++) baseline[i] = (byte)Math.Clamp((int)baseline[i], 10, 245);
        var image = new PngImage(Width, Height, baseline);

        var shifted = new PngImage(Width, Height, baseline.Select(b => (byte)(b + 2)).ToArray());
        Assert.False(Passes(ImageDiff.Compare(image, shifted, PixelThreshold)));

        byte[] blob = (byte[])baseline.Clone();
        for (int p = 0; p < Width * Height / 100; p++) blob[3 * p] = (byte)(blob[3 * p] > 128 ? 0 : 255);
        Assert.False(Passes(ImageDiff.Compare(image, new PngImage(Width, Height, blob), PixelThreshold)));

        byte[] fewFlips = (byte[])baseline.Clone();
        for (int p = 0; p < 20; p++) fewFlips[3 * (p * 401)] = (byte)(fewFlips[3 * (p * 401)] > 128 ? 0 : 255);
        Assert.True(Passes(ImageDiff.Compare(image, new PngImage(Width, Height, fewFlips), PixelThreshold)));
    }

    private static bool Passes(ImageDiff d) => d.FractionOverThreshold <= MaxFractionOver && d.MeanAbsDiff < MaxMeanAbsDiff;
}
