using System;
using System.IO;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.Rendering;
using XPrimeRay.SceneHost.Tests.SceneFile;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Godot;

/// <summary>The Godot demo project rendered headlessly from its .tscn (issue 7) against a committed golden image.</summary>
public class GodotDemoGoldenTests
{
    [Fact]
    public void DemoSceneRendersLikeItsGolden()
    {
        // Same metric and thresholds as the bundled-scene goldens (see GoldenImageTests for why they are tolerant).
        using var dir = new TempDirectory();
        string png = dir.File("main.png");
        HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = SceneFileTestSupport.RepositoryFile(Path.Combine("godot", "main.tscn")), OutputPng = png, Width = 128, Height = 72, SamplesPerPixel = 1,
        });
        string golden = SceneFileTestSupport.RepositoryFile(Path.Combine("tests", "SceneHost.Tests", "Golden", "Godot", "main.png"));
        if (Environment.GetEnvironmentVariable(GoldenImageTests.UpdateVariable) == "1")
        {
            Directory.CreateDirectory(Path.GetDirectoryName(golden)!);
            File.Copy(png, golden, overwrite: true);
            return;
        }
        Assert.True(File.Exists(golden), $"no golden for the Godot demo ({golden}); generate it with {GoldenImageTests.UpdateVariable}=1");
        ImageDiff diff = ImageDiff.Compare(PngImage.Load(golden), PngImage.Load(png), GoldenImageTests.PixelThreshold);
        Assert.True(diff.FractionOverThreshold <= GoldenImageTests.MaxFractionOver && diff.MeanAbsDiff < GoldenImageTests.MaxMeanAbsDiff,
            $"the Godot demo differs from its golden: {diff}");
    }
}
