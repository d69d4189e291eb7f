using System;
using System.Collections.Generic;

namespace XPrimeRay.RendererCore.Telemetry;

/// <summary>Summary of a rolling window of step times.</summary>
public readonly record struct WindowSummary(int Count, double MeanMs, double MinMs, double MaxMs, double P95Ms);

/// <summary>One failed invariant check.</summary>
public sealed record InvariantViolation(string Check, string Detail);

/// <summary>
/// Rolling-window frame summaries and invariant checks (charter §12 PerfStats): step times over the last
/// <see cref="WindowSize"/> steps, budget overruns, and film checks (no NaN radiance, segments per ray
/// within the configured bound).
/// </summary>
public sealed class PerfStats
{
    public const int WindowSize = 120;
    private readonly Queue<double> _window = new();

    public long BudgetOverruns { get; private set; }

    public void RecordStep(double milliseconds, double budgetMs)
    {
        _window.Enqueue(milliseconds);
        if (_window.Count > WindowSize) _window.Dequeue();
        if (milliseconds > budgetMs) BudgetOverruns++;
    }

    public WindowSummary Summary()
    {
        if (_window.Count == 0) return default;
        var sorted = new List<double>(_window);
        sorted.Sort();
        double sum = 0;
        foreach (double v in sorted) sum += v;
        return new WindowSummary(sorted.Count, sum / sorted.Count, sorted[0], sorted[^1], sorted[(int)Math.Ceiling(0.95 * sorted.Count) - 1]);
    }

    /// <summary>Checks a film's radiance and its counters; returns every violation found (empty when all hold).</summary>
    public static IReadOnlyList<InvariantViolation> Check(ReadOnlySpan<float> radiance, RenderStats stats, int maxSegmentsPerRay)
    {
        var list = new List<InvariantViolation>();
        int nan = 0;
        foreach (float v in radiance) if (float.IsNaN(v)) nan++;
        if (nan > 0) list.Add(new InvariantViolation("no-nan", $"{nan} radiance values are NaN"));
        if (stats.MaxSegmentsPerRay > maxSegmentsPerRay || (stats.Rays > 0 && stats.Segments > stats.Rays * (long)maxSegmentsPerRay))
            list.Add(new InvariantViolation("segments-per-ray", $"a ray produced {stats.MaxSegmentsPerRay} segments ({stats.Segments} for {stats.Rays} rays); the bound is {maxSegmentsPerRay} per ray"));
        return list;
    }
}
