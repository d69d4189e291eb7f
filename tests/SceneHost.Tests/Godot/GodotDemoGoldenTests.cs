using System;
using System.IO;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.Rendering;
using XPrimeRay.SceneHost.Tests.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>
/// The Godot demo project's scenes rendered headlessly from their .tscn against committed golden images: main.tscn
/// (issue 7: a GRIN lens, meshes), blackhole.tscn (a MetricSource3D: Kerr with a disk, the node rolled 20°) and wormhole.tscn (a WormholeMouth3D whose
/// far side is universes/far_world.tscn).
/// </summary>
public class GodotDemoGoldenTests
{
    [Theory]
    [InlineData("main")]
    [InlineData("blackhole")]
    [InlineData("wormhole")]
    public void DemoSceneRendersLikeItsGolden(string scene)
    {
        // Same metric and thresholds as the bundled-scene goldens (see GoldenImageTests for why they are tolerant).
        using var dir = new TempDirectory();
        string png = dir.File(scene + ".png");
        HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = SceneFileTestSupport.RepositoryFile(Path.Combine("godot", scene + ".tscn")), OutputPng = png, Width = 128, Height = 72, SamplesPerPixel = 1,
        });
        string golden = SceneFileTestSupport.RepositoryFile(Path.Combine("tests", "SceneHost.Tests", "Golden", "Godot", scene + ".png"));
        if (Environment.GetEnvironmentVariable(GoldenImageTests.UpdateVariable) == "1")
        {
            Directory.CreateDirectory(Path.GetDirectoryName(golden)!);
            File.Copy(png, golden, overwrite: true);
            return;
        }
        Assert.True(File.Exists(golden), $"no golden for the Godot demo {scene} ({golden}); generate it with {GoldenImageTests.UpdateVariable}=1");
        var diff = ImageDiff.Compare(PngImage.Load(golden), PngImage.Load(png), GoldenImageTests.PixelThreshold);
        Assert.True(diff.FractionOverThreshold <= GoldenImageTests.MaxFractionOver && diff.MeanAbsDiff < GoldenImageTests.MaxMeanAbsDiff,
            $"the Godot demo {scene} differs from its golden: {diff}");
    }
}
