namespace XPrimeRay.RendererCore.Scheduler;

/// <summary>
/// Per-RenderStep budgets of the frame orchestrator (charter §10). A step stops starting new bands when any
/// soft budget is reached; it always finishes the band it is in and always renders at least one row, so no
/// step can stall and no pixel is dropped — unfinished rows wait for the next step.
/// </summary>
public sealed record FrameBudgets
{
    /// <summary>Wall time a step aims to spend (soft).</summary>
    public double UpdateEveryFrameBudgetMs { get; init; } = 16;
    /// <summary>Rows a step may render at most.</summary>
    public int UpdateEveryFrameMaxRowsPerStep { get; init; } = 64;
    /// <summary>A band slower than this is a budget overrun; the next band shrinks to one row.</summary>
    public double RenderStepMaxMs { get; init; } = 100;
    /// <summary>Pixel-samples a step may render at most.</summary>
    public long RenderStepMaxPixelsPerFrame { get; init; } = 1 << 20;
    /// <summary>Segments a step may produce at most.</summary>
    public long RenderStepMaxSegmentsPerFrame { get; init; } = 1 << 24;
    /// <summary>Rows of the first band; later bands adapt to the measured time per row.</summary>
    public int RowsPerFrame { get; init; } = 4;
    /// <summary>Adapt the band height to the time budget.</summary>
    public bool AdaptiveRows { get; init; } = true;
}
