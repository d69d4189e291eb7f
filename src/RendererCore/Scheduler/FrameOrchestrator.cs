using System;
using System.Diagnostics;
using System.Threading;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.RendererCore.Telemetry;

namespace XPrimeRay.RendererCore.Scheduler;

/// <summary>Result of one <see cref="FrameOrchestrator.RenderStep"/>.</summary>
public readonly record struct StepReport(bool Ran, int Rows, long PixelSamples, long Segments, double Milliseconds, bool FrameComplete);

/// <summary>
/// Host-independent GrinFilmCamera.RenderStep() (charter §2, §10): each call renders a bounded amount of the
/// frame — whole row bands within <see cref="FrameBudgets"/> — and returns. The film is progressive: pass k
/// adds sample k to every pixel (sample streams are per pixel), so after k passes the image equals a one-shot
/// render with k samples per pixel, whatever the band split. Re-entrant calls are refused, not queued.
/// </summary>
public sealed class FrameOrchestrator
{
    private readonly SceneSnapshot _snapshot;
    private readonly IBandRenderer _bands;
    private readonly FrameBudgets _budgets;
    private readonly int _threads;
    private readonly int _spp;
    private readonly bool _serialPass2;
    private int _inStep;
    private int _nextRow, _samplePass, _rowsPerBand;
    private double _msPerRow = -1;
    private OrchestratorTelemetry _t = new();
    // Written by refused callers on other threads while the owning step rewrites _t, so kept apart and atomic.
    private long _reentryRefused;

    /// <param name="snapshot">The frame's immutable scene.</param>
    /// <param name="budgets">Per-step time and row budgets and the guard limits.</param>
    /// <param name="threads">Worker threads for Pass-1 and Pass-2.</param>
    /// <param name="bands">The band renderer (default: the one <see cref="BandRenderers"/> makes for the snapshot).</param>
    /// <param name="maxSegmentsPerRay">Per-ray segment cap handed to the default band renderer.</param>
    /// <param name="serialPass2">Run Pass-2 on the calling thread (the Legacy backend's host physics constraint).</param>
    public FrameOrchestrator(SceneSnapshot snapshot, FrameBudgets budgets, int threads, IBandRenderer? bands = null, int maxSegmentsPerRay = 1 << 16,
        bool serialPass2 = false)
    {
        _serialPass2 = serialPass2;
        _snapshot = snapshot;
        _budgets = budgets;
        _threads = Math.Max(1, threads);
        _spp = Math.Max(1, snapshot.Camera.SamplesPerPixel);
        _bands = bands ?? BandRenderers.Create(snapshot, new FilmBuffer(snapshot.Camera.Width, snapshot.Camera.Height), maxSegmentsPerRay,
            deferPass2: serialPass2, threads: _threads);
        _rowsPerBand = Math.Max(1, budgets.RowsPerFrame);
    }

    public FilmBuffer Film => _bands.Film;
    public RenderStats Stats { get; } = new();
    public OrchestratorTelemetry Telemetry => _t with { ReentryRefused = Interlocked.Read(ref _reentryRefused) };
    /// <summary>Sample passes finished over the whole film.</summary>
    public int SamplePassesDone => _samplePass;
    /// <summary>Next row of the current pass.</summary>
    public int NextRow => _nextRow;
    public bool IsComplete => _samplePass >= _spp;
    /// <summary>Rolling per-step timings and invariant checks.</summary>
    public PerfStats Perf { get; } = new();

    /// <summary>Renders bands until a budget is reached or the frame is complete.</summary>
    public StepReport RenderStep()
    {
        if (Interlocked.CompareExchange(ref _inStep, 1, 0) != 0)
        {
            Interlocked.Increment(ref _reentryRefused);
            return default;
        }
        try
        {
            _t = _t with { Steps = _t.Steps + 1 };
            if (IsComplete)
            {
                _t = _t with { NoProgressExits = _t.NoProgressExits + 1 };
                return new StepReport(false, 0, 0, 0, 0, true);
            }
            long start = Stopwatch.GetTimestamp();
            int rows = 0;
            long pixels = 0, segments = 0;
            int width = Film.Width, height = Film.Height;
            while (!IsComplete)
            {
                int bandRows = Math.Min(Math.Min(_rowsPerBand, height - _nextRow), Math.Max(1, _budgets.UpdateEveryFrameMaxRowsPerStep - rows));
                BandResult r = _bands.RenderBand(_nextRow, bandRows, _samplePass, 1, _threads, _serialPass2, Stats);
                rows += r.Rows; pixels += (long)r.Rows * width; segments += r.Segments;
                CountGuards(r);
                Adapt(r);
                _nextRow += r.Rows;
                if (_nextRow >= height) { _nextRow = 0; _samplePass++; }
                if (IsComplete) break; // the frame ended this step, not a budget
                double elapsed = Stopwatch.GetElapsedTime(start).TotalMilliseconds;
                if (elapsed >= _budgets.UpdateEveryFrameBudgetMs) { _t = _t with { StoppedByTime = _t.StoppedByTime + 1 }; break; }
                if (rows >= _budgets.UpdateEveryFrameMaxRowsPerStep) { _t = _t with { StoppedByRows = _t.StoppedByRows + 1 }; break; }
                if (pixels >= _budgets.RenderStepMaxPixelsPerFrame) { _t = _t with { StoppedByPixels = _t.StoppedByPixels + 1 }; break; }
                if (segments >= _budgets.RenderStepMaxSegmentsPerFrame) { _t = _t with { StoppedBySegments = _t.StoppedBySegments + 1 }; break; }
            }
            double ms = Stopwatch.GetElapsedTime(start).TotalMilliseconds;
            Perf.RecordStep(ms, _budgets.UpdateEveryFrameBudgetMs);
            return new StepReport(true, rows, pixels, segments, ms, IsComplete);
        }
        finally { Volatile.Write(ref _inStep, 0); }
    }

    /// <summary>Runs steps until the frame is complete, <paramref name="deadline"/> passes or cancellation.</summary>
    public void RunUntil(TimeSpan? deadline, CancellationToken cancellation, IProgress<RenderProgress>? progress = null)
    {
        var clock = Stopwatch.StartNew();
        while (!IsComplete && !cancellation.IsCancellationRequested && (deadline is null || clock.Elapsed < deadline))
        {
            RenderStep();
            progress?.Report(Progress((long)_samplePass * Film.Height + _nextRow, (long)_spp * Film.Height));
        }
    }

    /// <summary>Rows done of rows to do, both scaled down together when spp × height exceeds an int (e.g. --spp 100000000).</summary>
    private static RenderProgress Progress(long done, long total)
    {
        long scale = total / int.MaxValue + 1;
        return new RenderProgress((int)(done / scale), (int)(total / scale));
    }

    private void CountGuards(in BandResult r)
    {
        _t = _t with
        {
            Bands = _t.Bands + 1,
            NoHitBands = _t.NoHitBands + (r.Hits == 0 ? 1 : 0),
            NoCandidateBands = _t.NoCandidateBands + (r.Candidates == 0 ? 1 : 0),
            BudgetOverruns = _t.BudgetOverruns + (r.Milliseconds > _budgets.RenderStepMaxMs ? 1 : 0),
            StuckBands = _t.StuckBands + (r.Rows == 1 && r.Milliseconds > _budgets.RenderStepMaxMs ? 1 : 0),
        };
    }

    private void Adapt(in BandResult r)
    {
        if (r.Milliseconds > _budgets.RenderStepMaxMs) { _rowsPerBand = 1; return; }
        if (!_budgets.AdaptiveRows || r.Rows == 0) return;
        double perRow = r.Milliseconds / r.Rows;
        // Exponential smoothing keeps one slow band from collapsing the band height.
        _msPerRow = _msPerRow < 0 ? perRow : 0.7 * _msPerRow + 0.3 * perRow;
        int fit = _msPerRow > 0 ? (int)(0.5 * _budgets.UpdateEveryFrameBudgetMs / _msPerRow) : _budgets.UpdateEveryFrameMaxRowsPerStep;
        _rowsPerBand = Math.Clamp(fit, 1, Math.Max(1, _budgets.UpdateEveryFrameMaxRowsPerStep));
    }
}
