namespace XPrimeRay.RendererCore.Scheduler;

/// <summary>What the orchestrator's guards and budgets did, counted over its lifetime.</summary>
public sealed record OrchestratorTelemetry
{
    public long Steps { get; init; }
    public long Bands { get; init; }
    /// <summary>RenderStep called while another was running (the re-entry guard refused it).</summary>
    public long ReentryRefused { get; init; }
    /// <summary>Steps that rendered nothing because the frame was already complete.</summary>
    public long NoProgressExits { get; init; }
    /// <summary>Bands in which no ray hit geometry.</summary>
    public long NoHitBands { get; init; }
    /// <summary>Bands whose segments found no broadphase candidate at all.</summary>
    public long NoCandidateBands { get; init; }
    /// <summary>Single-row bands slower than RenderStepMaxMs (they still complete: nothing is dropped).</summary>
    public long StuckBands { get; init; }
    /// <summary>Bands slower than RenderStepMaxMs.</summary>
    public long BudgetOverruns { get; init; }
    /// <summary>Steps ended by each budget.</summary>
    public long StoppedByTime { get; init; }
    public long StoppedByRows { get; init; }
    public long StoppedByPixels { get; init; }
    public long StoppedBySegments { get; init; }
}
