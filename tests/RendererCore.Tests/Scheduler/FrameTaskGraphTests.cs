using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Scheduler;

public class FrameTaskGraphTests
{
    private static readonly SceneDescription Scene = OrchestrationScenes.Lens(spp: 2);
    private static readonly Lazy<FilmBuffer> OneShot = new(() =>
        FrameRenderer.Render(SnapshotBuilder.Build(Scene), new RenderOptions { Threads = 1, RowsPerBand = 4 }, new RenderStats()));

    [Theory]
    [InlineData(1, 1)]
    [InlineData(1, 5)]
    [InlineData(2, 3)]
    [InlineData(2, 18)]
    [InlineData(2, 64)]
    public void CoreAndLegacyEqualTheOneShotRenderBitForBit(int threads, int rowsPerBand)
    {
        var options = new RenderOptions { Threads = threads, RowsPerBand = rowsPerBand };
        FilmBuffer core = new CoreBackend().RenderFrame(Scene, options, new RenderStats());
        FilmBuffer legacy = new LegacyBackend().RenderFrame(Scene, options, new RenderStats());
        OrchestrationScenes.AssertIdentical(OneShot.Value, core);
        OrchestrationScenes.AssertIdentical(OneShot.Value, legacy);
        Assert.Equal(OrchestrationScenes.Height, core.RowsDone);
    }

    [Fact]
    public void NodesAndDependenciesAreAsDocumented()
    {
        const int rowsPerBand = 4; // 18 rows → 5 bands, the last one clipped to 2 rows
        var graph = FrameTaskGraph.Build(Scene, new RenderOptions { Threads = 2, RowsPerBand = rowsPerBand }, new RenderStats(), new FrameGraphResult());
        var deps = graph.Nodes.ToDictionary(n => n.Name, n => n.Dependencies.Select(d => d.Name).OrderBy(x => x, StringComparer.Ordinal).ToArray());
        string[] S(params string[] names) => names.OrderBy(x => x, StringComparer.Ordinal).ToArray();

        Assert.Equal(S(), deps["snapshot.entities"]);
        Assert.Equal(S("snapshot.entities"), deps["snapshot.fieldTlas"]);
        Assert.Equal(S("snapshot.entities"), deps["snapshot.geometryTlas"]);
        Assert.Equal(S("snapshot.fieldTlas"), deps["snapshot.curvatureGrid"]);
        Assert.Equal(S("snapshot.fieldTlas"), deps["snapshot.fieldGrid"]);
        Assert.Equal(S("snapshot.geometryTlas", "snapshot.curvatureGrid", "snapshot.fieldGrid"), deps["snapshot.assemble"]);
        const int bands = 5;
        for (int b = 0; b < bands; b++)
        {
            Assert.Equal(b >= FrameTaskGraph.BandsInFlight ? S("snapshot.assemble", $"pass2[{b - 2}]") : S("snapshot.assemble"), deps[$"pass1[{b}]"]);
            Assert.Equal(b > 0 ? S($"pass1[{b}]", $"pass2[{b - 1}]") : S($"pass1[{b}]"), deps[$"pass2[{b}]"]);
        }
        Assert.Equal(S(Enumerable.Range(0, bands).Select(b => $"pass2[{b}]").ToArray()), deps["resolve"]);
        Assert.Equal(6 + 2 * bands + 1, graph.Nodes.Count);
    }

    [Fact]
    public void ARunCompletesNodesInDependencyOrder()
    {
        var result = new FrameGraphResult();
        var graph = FrameTaskGraph.Build(Scene, new RenderOptions { Threads = 2, RowsPerBand = 3 }, new RenderStats(), result);
        graph.Run(3);
        var at = graph.CompletionOrder.Select((n, k) => (n, k)).ToDictionary(t => t.n, t => t.k);
        Assert.Equal(graph.Nodes.Count, at.Count);
        foreach (TaskNode node in graph.Nodes)
            foreach (TaskNode d in node.Dependencies)
                Assert.True(at[node.Name] > at[d.Name], $"{node.Name} finished before its dependency {d.Name}");
        Assert.True(result.Completed);
        Assert.NotNull(result.Snapshot);
        OrchestrationScenes.AssertIdentical(OneShot.Value, result.Film!);
    }

    [Fact]
    public void ACancelledFrameReturnsAValidPrefix()
    {
        using var cts = new CancellationTokenSource();
        int reports = 0;
        var progress = new SyncProgress<RenderProgress>(_ => { if (++reports == 2) cts.Cancel(); });
        // One worker: after the second Pass-2 reports and cancels, no further node may start.
        FrameGraphResult r = FrameTaskGraph.Render(Scene, new RenderOptions { Threads = 1, RowsPerBand = 4, Cancellation = cts.Token, Progress = progress }, new RenderStats());
        Assert.False(r.Completed);
        FilmBuffer f = r.Film!;
        Assert.Equal(8, f.RowsDone);
        int prefix = 8 * OrchestrationScenes.Width;
        Assert.Equal(OneShot.Value.Radiance.Take(prefix * 3), f.Radiance.Take(prefix * 3));
        Assert.Equal(OneShot.Value.Termination.Take(prefix), f.Termination.Take(prefix));
        Assert.All(f.SampleCount.Skip(prefix), n => Assert.Equal(0, n));
        Assert.All(f.SampleCount.Take(prefix), n => Assert.Equal(2, n));
    }

    [Fact]
    public void AFrameCancelledBeforeItsSnapshotReturnsAnEmptyFilmLikeLegacy()
    {
        using var cts = new CancellationTokenSource();
        cts.Cancel();
        var options = new RenderOptions { Threads = 2, Cancellation = cts.Token };
        FilmBuffer core = new CoreBackend().RenderFrame(Scene, options, new RenderStats());
        FilmBuffer legacy = new LegacyBackend().RenderFrame(Scene, options, new RenderStats());
        foreach (FilmBuffer f in new[] { core, legacy })
        {
            Assert.Equal((OrchestrationScenes.Width, OrchestrationScenes.Height), (f.Width, f.Height));
            Assert.Equal(0, f.RowsDone);
            Assert.All(f.SampleCount, n => Assert.Equal(0, n));
        }
    }
}
