using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Rendering;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Rendering;

/// <summary>
/// Ctrl-C on every bundled scene, whatever its tier: the render stops after the band in flight and still writes a valid
/// image of the rows it finished (the CLI then exits 130; the signal path itself is tested on a process in
/// Relativity/MetricSceneCliTests).
/// </summary>
public class CancellationTests
{
    public static IEnumerable<object[]> Scenes() => BundledScenes.Names().Select(n => new object[] { n });

    [Theory]
    [MemberData(nameof(Scenes))]
    public void CancelledMidFrameKeepsTheFinishedRows(string scene)
    {
        using var dir = new TempDirectory();
        using var cancel = new CancellationTokenSource();
        var progress = new CancelAfterFirstBand(cancel);
        RenderOutcome o = HeadlessRenderer.Run(new RenderRequest
        {
            ScenePath = BundledScenes.Scene(scene), OutputPng = dir.File("out.png"), Width = 40, Height = 64, SamplesPerPixel = 1,
            Threads = 1, Overrides = new RendererCore.Config.ResearchModeOverrides { Budget = new() { RowsPerBand = 4 } },
        }, progress, cancel.Token);
        Assert.False(o.Complete);
        Assert.InRange(o.Film.RowsDone, 1, 63);
        var png = PngImage.Load(dir.File("out.png"));
        Assert.Equal((40, 64), (png.Width, png.Height));
        Assert.Equal($"{o.Film.RowsDone}/64", PngText.Read(dir.File("out.png"))["xprimeray.rows"]);
    }

    private sealed class CancelAfterFirstBand(CancellationTokenSource cancel) : IProgress<RenderProgress>
    {
        public void Report(RenderProgress value) { if (value.RowsDone > 0) cancel.Cancel(); }
    }
}
