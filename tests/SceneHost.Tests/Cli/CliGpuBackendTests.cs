using System.IO;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// <c>--backend gpu</c> through the real command tree: wired into render, refused where it does not apply. Without a CUDA
/// device the kernels run on ILGPU's CPU accelerator, where the image must equal the core backend's (pixels and linear radiance, byte for byte).
/// </summary>
[Collection(ConsoleCollection.Name)]
public class CliGpuBackendTests
{
    [Theory]
    [InlineData("kerr-disk")]
    [InlineData("luneburg")]
    public void GpuRenderWritesTheCoreImage(string scene)
    {
        using var dir = new OutputFolder();
        // The gpu backend reads the sky and surfaces at each ray's centre: the core render it must equal runs without ray footprints.
        string copy = dir.File(scene + ".json");
        var root = System.Text.Json.Nodes.JsonNode.Parse(File.ReadAllText(BundledScenes.Scene(scene)), null,
            new System.Text.Json.JsonDocumentOptions { CommentHandling = System.Text.Json.JsonCommentHandling.Skip, AllowTrailingCommas = true })!.AsObject();
        if (root["render"] is not System.Text.Json.Nodes.JsonObject render) root["render"] = render = new System.Text.Json.Nodes.JsonObject();
        render["footprints"] = false;
        File.WriteAllText(copy, root.ToJsonString());
        string[] common = [copy, "--width", "24", "--height", "16"];
        CliResult gpu = CliRunner.Run(["render", .. common, "-o", dir.File("gpu.png"), "--linear", dir.File("gpu.pfm"), "--stats", dir.File("gpu.json"), "--backend", "gpu"]);
        Assert.True(gpu.ExitCode == 0, gpu.ToString());
        CliResult core = CliRunner.Run(["render", .. common, "-o", dir.File("core.png"), "--linear", dir.File("core.pfm"), "--stats", dir.File("core.json"), "--backend", "core"]);
        Assert.True(core.ExitCode == 0, core.ToString());
        // Which Pass-2 ran: the gpu backend's split of the camera rays, in the stats file and the summary; none for core.
        var stats = System.Text.Json.Nodes.JsonNode.Parse(File.ReadAllText(dir.File("gpu.json")))!;
        long device = (long)stats["pass2"]!["device_rays"]!, host = (long)stats["pass2"]!["host_rays"]!;
        Assert.Equal((long)stats["counters"]!["rays"]!, device + host);
        Assert.Contains($"pass-2 on the device for {device} camera rays, on the host for {host} ", gpu.StdErr);
        Assert.Null(System.Text.Json.Nodes.JsonNode.Parse(File.ReadAllText(dir.File("core.json")))!["pass2"]);
        Assert.DoesNotContain("pass-2 on the device", core.StdErr);
        var backend = (XPrimeRay.GpuBackend.GpuRenderBackend)XPrimeRay.RendererCore.RenderBackends.BackendSelector.Create(
            XPrimeRay.RendererCore.RenderBackends.BackendMode.Gpu);
        if (backend.Device.IsCuda) return; // on a card the films agree within the tolerance GpuBackend.Tests states, not byte for byte
        // The files differ only in their provenance (the command line); pixels and linear radiance must be equal.
        Assert.Equal(PngImage.Load(dir.File("core.png")).Rgb, PngImage.Load(dir.File("gpu.png")).Rgb);
        Assert.Equal(File.ReadAllBytes(dir.File("core.pfm")), File.ReadAllBytes(dir.File("gpu.pfm")));
    }

    [Fact]
    public void AnExpressionFieldIsRefusedNamingTheAlternative()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run("render", BundledScenes.Scene("sphere-expression"), "-o", dir.File("x.png"), "--width", "8", "--height", "8", "--backend", "gpu");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("error: gpu backend: field '", r.StdErr);
        Assert.Contains("has an Expression curve", r.StdErr);
        Assert.Contains("render it with --backend core", r.StdErr);
    }

    [Fact]
    public void ATimeBudgetIsRefusedWithTheGpuBackend()
    {
        using var dir = new OutputFolder();
        CliResult r = CliRunner.Run("render", BundledScenes.Scene("kerr-disk"), "-o", dir.File("x.png"), "--width", "8", "--height", "8",
            "--backend", "gpu", "--time-budget", "5");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("the gpu backend renders whole frames", r.StdErr);
    }
}
