using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Orchestration;

public class TimeBudgetTests
{
    [Fact]
    public void ATinyBudgetStillWritesAValidPartialImage()
    {
        using var dir = new TempDirectory();
        string scene = OrchestrationFiles.WriteScene(dir, spp: 4);
        RenderOutcome o = HeadlessRenderer.Run(new RenderRequest { ScenePath = scene, OutputPng = dir.File("out.png"), Threads = 2, TimeBudgetSeconds = 1e-6 });
        Assert.False(o.Complete);
        Assert.InRange(o.SamplePassesDone, 0, 3);
        LinearRgbImage png = ImageLoader.Load(dir.File("out.png"));
        Assert.Equal((OrchestrationFiles.Width, OrchestrationFiles.Height), (png.Width, png.Height));
        Assert.Empty(o.Violations);
        // Rows with samples form a prefix; the rest of the film is untouched, not half-written.
        int rowsWithSamples = Enumerable.Range(0, o.Film.Height).Count(y => o.Film.SampleCount[y * o.Film.Width] > 0);
        Assert.Equal(o.Film.RowsDone, rowsWithSamples);
        Assert.True(o.Film.RowsDone < o.Film.Height);
    }

    [Fact]
    public void AGenerousBudgetCompletesAndEqualsTheUnbudgetedRender()
    {
        using var dir = new TempDirectory();
        string scene = OrchestrationFiles.WriteScene(dir, spp: 4);
        RenderOutcome budgeted = HeadlessRenderer.Run(new RenderRequest { ScenePath = scene, OutputPng = dir.File("budget.png"), Threads = 2, TimeBudgetSeconds = 600 });
        RenderOutcome plain = HeadlessRenderer.Run(new RenderRequest { ScenePath = scene, OutputPng = dir.File("plain.png"), Threads = 2 });
        Assert.True(budgeted.Complete);
        Assert.Equal(4, budgeted.SamplePassesDone);
        Assert.Equal(plain.SamplePassesDone, budgeted.SamplePassesDone);
        Assert.Equal(plain.Film.Radiance, budgeted.Film.Radiance);
        Assert.Equal(plain.Film.Termination, budgeted.Film.Termination);
        Assert.Equal(plain.Film.InstanceId, budgeted.Film.InstanceId);
        // Same pixels; the files differ only in the effective-configuration text chunks (the budget is an effective value).
        Assert.Equal(PngImage.Load(dir.File("plain.png")).Rgb, PngImage.Load(dir.File("budget.png")).Rgb);
        Assert.NotEqual(PngText.Read(dir.File("plain.png"))["xprimeray.config_hash"], PngText.Read(dir.File("budget.png"))["xprimeray.config_hash"]);
        Assert.Equal(plain.Stats.Rays, budgeted.Stats.Rays);
    }
}
