using System;
using System.Diagnostics;

namespace XPrimeRay.RendererCore.Telemetry;

/// <summary>Times a stage into <see cref="RenderStats"/>: <c>using (new PerfScope(stats, "pass1")) { … }</c>.</summary>
public readonly struct PerfScope : IDisposable
{
    private readonly RenderStats _stats;
    private readonly string _stage;
    private readonly long _start;

    public PerfScope(RenderStats stats, string stage) { _stats = stats; _stage = stage; _start = Stopwatch.GetTimestamp(); }

    public void Dispose() => _stats.AddStage(_stage, Stopwatch.GetElapsedTime(_start).TotalMilliseconds);
}
