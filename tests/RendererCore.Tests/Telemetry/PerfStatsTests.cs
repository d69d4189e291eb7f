using System;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Telemetry;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Telemetry;

public class PerfStatsTests
{
    /// <summary>Nearest-rank p95 by brute force: the smallest value that at least 95 % of the window is ≤ to.</summary>
    private static double BruteP95(double[] v) => v.Where(x => 100 * v.Count(y => y <= x) >= 95 * v.Length).Min();

    [Theory]
    [InlineData(1)]
    [InlineData(7)]
    [InlineData(20)]
    [InlineData(119)]
    [InlineData(120)]
    [InlineData(121)]
    [InlineData(500)]
    public void SummaryMatchesABruteForceSummaryOfTheLast120Steps(int steps)
    {
        var rng = new Random(steps);
        // Whole milliseconds with repeats, so ties at the percentile are exercised.
        double[] all = Enumerable.Range(0, steps).Select(_ => (double)rng.Next(0, 40)).ToArray();
        var perf = new PerfStats();
        foreach (double ms in all) perf.RecordStep(ms, budgetMs: 16);
        double[] window = all.Skip(Math.Max(0, steps - PerfStats.WindowSize)).ToArray();
        WindowSummary s = perf.Summary();
        Assert.Equal(window.Length, s.Count);
        Assert.Equal(window.Average(), s.MeanMs, 12); // sum of ≤ 120 small integers is exact; only the division rounds
        Assert.Equal(window.Min(), s.MinMs);
        Assert.Equal(window.Max(), s.MaxMs);
        Assert.Equal(BruteP95(window), s.P95Ms);
        Assert.Equal(all.Count(ms => ms > 16), perf.BudgetOverruns); // overruns count over all steps, not the window
    }

    [Fact]
    public void AnEmptyWindowSummarisesToZero() => Assert.Equal(default, new PerfStats().Summary());

    [Fact]
    public void ExactlyOnBudgetIsNotAnOverrun()
    {
        var perf = new PerfStats();
        perf.RecordStep(16, 16);
        perf.RecordStep(16.000001, 16);
        Assert.Equal(1, perf.BudgetOverruns);
    }

    [Fact]
    public void CheckFindsNanRadianceAndTooManySegmentsPerRay()
    {
        var film = new FilmBuffer(4, 2);
        var stats = new RenderStats();
        stats.Add(new RowCounters { Rays = 8, Segments = 8 * 5 });
        Assert.Empty(PerfStats.Check(film.Radiance, stats, maxSegmentsPerRay: 5));

        film.Radiance[3] = float.NaN;
        film.Radiance[10] = float.NaN;
        stats.Add(new RowCounters { Segments = 1 }); // 41 segments for 8 rays: above 5 per ray
        var v = PerfStats.Check(film.Radiance, stats, maxSegmentsPerRay: 5);
        Assert.Equal(["no-nan", "segments-per-ray"], v.Select(x => x.Check));
        Assert.Contains("2 radiance values", v[0].Detail);
    }

    [Fact]
    public void ARealRenderPassesItsInvariantChecks()
    {
        var stats = new RenderStats();
        FilmBuffer f = FrameRenderer.Render(XPrimeRay.RendererCore.Snapshot.SnapshotBuilder.Build(Scheduler.OrchestrationScenes.Lens(1)), new RenderOptions { Threads = 2, MaxSegmentsPerRay = 1 << 16 }, stats);
        Assert.Empty(PerfStats.Check(f.Radiance, stats, 1 << 16));
    }
}
