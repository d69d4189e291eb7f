using System;
using System.Collections.Generic;
using System.Linq;
using System.Threading;
using System.Threading.Tasks;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Scheduler;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.RendererCore.Transport;
using Xunit;

namespace XPrimeRay.RendererCore.Tests.Scheduler;

public class FrameOrchestratorTests
{
    private const int W = OrchestrationScenes.Width, H = OrchestrationScenes.Height, Spp = 4;
    private static readonly SceneSnapshot Lens4 = SnapshotBuilder.Build(OrchestrationScenes.Lens(Spp));
    private static readonly Lazy<FilmBuffer> OneShot4 = new(() => OneShot(Lens4));

    /// <summary>Budgets that never stop a step by time or band overrun, so only the budget under test acts.</summary>
    private static readonly FrameBudgets Unlimited = new()
    {
        UpdateEveryFrameBudgetMs = 1e9, RenderStepMaxMs = 1e9, UpdateEveryFrameMaxRowsPerStep = 1 << 20,
        RenderStepMaxPixelsPerFrame = long.MaxValue, RenderStepMaxSegmentsPerFrame = long.MaxValue,
    };

    private static FilmBuffer OneShot(SceneSnapshot s) => FrameRenderer.Render(s, new RenderOptions { Threads = 1, RowsPerBand = 5 }, new RenderStats());

    private static List<StepReport> RunToCompletion(FrameOrchestrator o, int maxSteps = 10_000)
    {
        var reports = new List<StepReport>();
        while (!o.IsComplete)
        {
            Assert.True(reports.Count < maxSteps, "orchestrator stalled");
            reports.Add(o.RenderStep());
        }
        return reports;
    }

    [Theory]
    [InlineData(1, 4, 64, true)]
    [InlineData(2, 3, 5, true)]
    [InlineData(2, 7, 7, false)]
    public void AllPassesEqualTheOneShotRenderBitForBit(int threads, int rowsPerFrame, int maxRows, bool adaptive)
    {
        var o = new FrameOrchestrator(Lens4, Unlimited with { RowsPerFrame = rowsPerFrame, UpdateEveryFrameMaxRowsPerStep = maxRows, AdaptiveRows = adaptive }, threads);
        RunToCompletion(o);
        Assert.Equal(Spp, o.SamplePassesDone);
        OrchestrationScenes.AssertIdentical(OneShot4.Value, o.Film);
        Assert.Equal((long)W * H * Spp, o.Stats.Rays);
    }

    [Fact]
    public void AfterKPassesTheFilmEqualsAOneShotRenderWithKSamples()
    {
        // One full pass per step: a step may render every row of the frame and no more.
        var o = new FrameOrchestrator(Lens4, Unlimited with { RowsPerFrame = H, UpdateEveryFrameMaxRowsPerStep = H, AdaptiveRows = false }, threads: 2);

        // k = 1: a one-shot spp=1 render shoots pixel centres, while pass 1 of an spp=4 frame uses jittered
        // sample 0, so the oracle is sample 0 alone rendered by a band renderer on the spp=4 snapshot.
        o.RenderStep();
        Assert.Equal(1, o.SamplePassesDone);
        var sample0 = new FilmBuffer(W, H);
        BandRenderers.Create(Lens4, sample0, 1 << 16).RenderBand(0, H, 0, 1, 1, false, new RenderStats());
        Assert.Equal(sample0.Radiance, o.Film.Radiance);
        Assert.Equal(sample0.Termination, o.Film.Termination);

        // k = 2, 3: the per-pixel sample stream does not depend on the camera's spp once it is above 1, so the
        // first k samples of the spp=4 frame are the samples of an spp=k frame, summed in the same order.
        for (int k = 2; k <= 3; k++)
        {
            o.RenderStep();
            Assert.Equal(k, o.SamplePassesDone);
            FilmBuffer reference = OneShot(SnapshotBuilder.Build(OrchestrationScenes.Lens(k)));
            Assert.Equal(reference.Radiance, o.Film.Radiance);
            Assert.Equal(reference.RadianceSum, o.Film.RadianceSum);
            Assert.All(o.Film.SampleCount, n => Assert.Equal(k, n));
        }
        o.RenderStep();
        OrchestrationScenes.AssertIdentical(OneShot4.Value, o.Film);
    }

    [Fact]
    public void MaxRowsPerStepCapsEveryStepExactly()
    {
        var o = new FrameOrchestrator(Lens4, Unlimited with { RowsPerFrame = 3, UpdateEveryFrameMaxRowsPerStep = 5 }, threads: 2);
        List<StepReport> steps = RunToCompletion(o);
        // 4 passes × 18 rows = 72 rows: 14 steps of exactly 5 rows, then the 2 left over.
        Assert.Equal(Enumerable.Repeat(5, 14).Append(2), steps.Select(s => s.Rows));
        Assert.Equal(14, o.Telemetry.StoppedByRows);
        Assert.Equal(0, o.Telemetry.StoppedByTime + o.Telemetry.StoppedByPixels + o.Telemetry.StoppedBySegments);
        OrchestrationScenes.AssertIdentical(OneShot4.Value, o.Film);
    }

    [Fact]
    public void PixelBudgetStopsStepsAndIsCounted()
    {
        // One-row bands of 32 pixel-samples; a budget of 64 stops each step after its second band.
        var o = new FrameOrchestrator(Lens4, Unlimited with { RowsPerFrame = 1, AdaptiveRows = false, RenderStepMaxPixelsPerFrame = 2 * W }, threads: 1);
        List<StepReport> steps = RunToCompletion(o);
        Assert.All(steps, s => Assert.Equal(2 * W, s.PixelSamples));
        Assert.Equal(36, steps.Count);
        // The last step ends because the frame is complete, not because of the budget.
        Assert.Equal(35, o.Telemetry.StoppedByPixels);
        OrchestrationScenes.AssertIdentical(OneShot4.Value, o.Film);
    }

    [Fact]
    public void SegmentBudgetStopsStepsAndIsCounted()
    {
        // Any band produces at least one segment, so a budget of one segment allows exactly one band per step.
        var o = new FrameOrchestrator(Lens4, Unlimited with { RowsPerFrame = 2, AdaptiveRows = false, RenderStepMaxSegmentsPerFrame = 1 }, threads: 1);
        List<StepReport> steps = RunToCompletion(o);
        Assert.All(steps, s => Assert.Equal(2, s.Rows));
        Assert.Equal(36, steps.Count);
        Assert.Equal(35, o.Telemetry.StoppedBySegments);
        Assert.Equal(o.Stats.Segments, steps.Sum(s => s.Segments));
    }

    [Fact]
    public void ATinyTimeBudgetStillRendersEveryStepAndCompletesWithoutDroppingPixels()
    {
        var o = new FrameOrchestrator(Lens4, Unlimited with { UpdateEveryFrameBudgetMs = 1e-9, RowsPerFrame = 4 }, threads: 1);
        List<StepReport> steps = RunToCompletion(o);
        Assert.All(steps, s => { Assert.True(s.Ran); Assert.True(s.Rows >= 1); });
        // Every step overruns 1e-9 ms after its first band; the adaptive height then fits (int)(0.5e-9 / msPerRow) = 0 → 1 row.
        Assert.Equal(4, steps[0].Rows);
        Assert.All(steps.Skip(1), s => Assert.Equal(1, s.Rows));
        Assert.Equal(1 + (Spp * H - 4), steps.Count);
        Assert.Equal(steps.Count - 1, o.Telemetry.StoppedByTime);
        Assert.All(o.Film.SampleCount, n => Assert.Equal(Spp, n));
        OrchestrationScenes.AssertIdentical(OneShot4.Value, o.Film);
    }

    [Fact]
    public void StepsAfterCompletionAreNoProgressExits()
    {
        SceneSnapshot s = SnapshotBuilder.Build(OrchestrationScenes.Lens(1));
        var o = new FrameOrchestrator(s, Unlimited, threads: 2);
        Assert.True(o.RenderStep().FrameComplete);
        StepReport a = o.RenderStep(), b = o.RenderStep();
        Assert.Equal(new StepReport(false, 0, 0, 0, 0, true), a);
        Assert.Equal(a, b);
        Assert.Equal(2, o.Telemetry.NoProgressExits);
        Assert.Equal(3, o.Telemetry.Steps);
    }

    [Fact]
    public void AStepCalledFromInsideAnotherIsRefusedAndCounted()
    {
        SceneSnapshot s = SnapshotBuilder.Build(OrchestrationScenes.Lens(1));
        var inner = BandRenderers.Create(s, new FilmBuffer(W, H), 1 << 16);
        FrameOrchestrator? o = null;
        var nested = new List<StepReport>();
        var hook = new HookedBands(inner, () => nested.Add(o!.RenderStep()));
        o = new FrameOrchestrator(s, Unlimited with { RowsPerFrame = 6, AdaptiveRows = false }, 1, hook);
        RunToCompletion(o);
        Assert.Equal(3, nested.Count); // one nested call per band: 18 rows / 6
        Assert.All(nested, r => Assert.Equal(default, r));
        Assert.Equal(3, o.Telemetry.ReentryRefused);
        Assert.Equal(1, o.Telemetry.Steps); // refused calls are not steps
        OrchestrationScenes.AssertIdentical(OneShot(s), o.Film);
    }

    [Fact]
    public void AStepFromASecondThreadWhileOneRunsIsRefused()
    {
        SceneSnapshot s = SnapshotBuilder.Build(OrchestrationScenes.Lens(1));
        var inner = BandRenderers.Create(s, new FilmBuffer(W, H), 1 << 16);
        FrameOrchestrator? o = null;
        StepReport fromOtherThread = new(true, -1, -1, -1, -1, true);
        var hook = new HookedBands(inner, () =>
        {
            if (fromOtherThread.Rows != -1) return;
            var other = new Thread(() => fromOtherThread = o!.RenderStep());
            other.Start();
            Assert.True(other.Join(TimeSpan.FromSeconds(10)));
        });
        o = new FrameOrchestrator(s, Unlimited with { RowsPerFrame = 6, AdaptiveRows = false }, 1, hook);
        RunToCompletion(o);
        Assert.Equal(default, fromOtherThread);
        Assert.Equal(1, o.Telemetry.ReentryRefused);
    }

    [Fact]
    public void ConcurrentStepsFromTwoThreadsLoseNoCounter()
    {
        SceneSnapshot s = SnapshotBuilder.Build(OrchestrationScenes.Lens(Spp));
        var inner = BandRenderers.Create(s, new FilmBuffer(W, H), 1 << 16);
        int bandCalls = 0;
        var hook = new HookedBands(inner, () => { Interlocked.Increment(ref bandCalls); Thread.SpinWait(2000); });
        var o = new FrameOrchestrator(s, Unlimited with { RowsPerFrame = 1, AdaptiveRows = false, UpdateEveryFrameMaxRowsPerStep = 3 }, 1, hook);
        long refused = 0, ran = 0;
        void Worker()
        {
            while (!o.IsComplete)
            {
                StepReport r = o.RenderStep();
                if (r.Ran) Interlocked.Increment(ref ran);
                else if (!r.FrameComplete) Interlocked.Increment(ref refused);
            }
        }
        // Dedicated threads: the pool is busy with other test classes and might run the two one after the other.
        var threads = new[] { new Thread(Worker), new Thread(Worker) };
        foreach (Thread t in threads) t.Start();
        foreach (Thread t in threads) Assert.True(t.Join(TimeSpan.FromSeconds(30)));
        OrchestratorTelemetry tel = o.Telemetry;
        // Refusals are counted without racing the owning step's counters: nothing is lost on either side.
        Assert.Equal(refused, tel.ReentryRefused);
        Assert.Equal(bandCalls, tel.Bands);
        Assert.Equal(ran, tel.Steps - tel.NoProgressExits);
        OrchestrationScenes.AssertIdentical(OneShot(s), o.Film);
    }

    [Fact]
    public void ASceneWithoutGeometryHasOnlyNoHitAndNoCandidateBands()
    {
        var o = new FrameOrchestrator(SnapshotBuilder.Build(OrchestrationScenes.Empty(1)), Unlimited with { RowsPerFrame = 4, AdaptiveRows = false }, threads: 2);
        RunToCompletion(o);
        OrchestratorTelemetry t = o.Telemetry;
        Assert.Equal(5, t.Bands); // 18 rows in bands of 4
        Assert.Equal(t.Bands, t.NoHitBands);
        Assert.Equal(t.Bands, t.NoCandidateBands);
        Assert.All(o.Film.Termination, c => Assert.NotEqual((byte)TerminationCode.Hit, c));
        Assert.All(o.Film.SampleCount, n => Assert.Equal(1, n)); // counted, not dropped
    }

    [Fact]
    public void NoHitBandsAreTheRowsWhoseFilmShowsNoHit()
    {
        SceneSnapshot s = SnapshotBuilder.Build(OrchestrationScenes.SmallBall());
        var o = new FrameOrchestrator(s, Unlimited with { RowsPerFrame = 1, AdaptiveRows = false }, threads: 2);
        RunToCompletion(o);
        // spp 1 and one-row bands: a band has a hit exactly when its row of the Termination AOV does.
        int rowsWithoutHit = Enumerable.Range(0, H).Count(y => Enumerable.Range(0, W).All(x => o.Film.Termination[y * W + x] != (byte)TerminationCode.Hit));
        OrchestratorTelemetry t = o.Telemetry;
        Assert.Equal(H, t.Bands);
        Assert.InRange(rowsWithoutHit, 1, H - 1);
        Assert.Equal(rowsWithoutHit, t.NoHitBands);
        // No candidate implies no hit; the sky rows far above the ball see no candidate at all.
        Assert.InRange(t.NoCandidateBands, 1, t.NoHitBands);
    }

    [Fact]
    public void ZeroMaxMsMakesEveryBandAnOverrunAndCollapsesBandsToOneRowWithoutLosingPixels()
    {
        var o = new FrameOrchestrator(Lens4, Unlimited with { RenderStepMaxMs = 0, RowsPerFrame = 4 }, threads: 2);
        RunToCompletion(o);
        OrchestratorTelemetry t = o.Telemetry;
        // The first band has 4 rows; every later band has collapsed to one row.
        Assert.Equal(1 + (Spp * H - 4), t.Bands);
        Assert.Equal(t.Bands, t.BudgetOverruns);
        Assert.Equal(t.Bands - 1, t.StuckBands);
        OrchestrationScenes.AssertIdentical(OneShot4.Value, o.Film);
    }

    [Fact]
    public void RunUntilStopsAtTheDeadlineAndOnCancellation()
    {
        var o = new FrameOrchestrator(Lens4, Unlimited with { UpdateEveryFrameBudgetMs = 1e-9, RowsPerFrame = 1 }, threads: 1);
        o.RunUntil(TimeSpan.Zero, CancellationToken.None);
        Assert.Equal(0, o.Telemetry.Steps);
        using var cts = new CancellationTokenSource();
        int reports = 0;
        o.RunUntil(null, cts.Token, new SyncProgress<RenderProgress>(p =>
        {
            Assert.Equal(Spp * H, p.Rows);
            Assert.Equal(++reports, p.RowsDone); // one row per step
            if (reports == 3) cts.Cancel();
        }));
        Assert.Equal(3, o.Telemetry.Steps);
        Assert.False(o.IsComplete);
    }

    /// <summary>Delegates to a real band renderer and runs a hook inside every band, as a host callback would.</summary>
    private sealed class HookedBands(IBandRenderer inner, Action hook) : IBandRenderer
    {
        public FilmBuffer Film => inner.Film;

        public BandResult RenderBand(int y0, int rows, int sample0, int samples, int threads, bool serialPass2, RenderStats stats)
        {
            hook();
            return inner.RenderBand(y0, rows, sample0, samples, threads, serialPass2, stats);
        }

        public void Pass1(int slot, int y0, int rows, int sample0, int samples, int threads, RenderStats stats) => inner.Pass1(slot, y0, rows, sample0, samples, threads, stats);
        public BandResult Pass2(int slot, int threads, bool serialPass2, RenderStats stats) => inner.Pass2(slot, threads, serialPass2, stats);
    }
}
