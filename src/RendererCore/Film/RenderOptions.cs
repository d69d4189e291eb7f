using System;
using System.Threading;

namespace XPrimeRay.RendererCore.Film;

/// <summary>Progress after a band: rows finished out of the frame's height.</summary>
public readonly record struct RenderProgress(int RowsDone, int Rows);

/// <summary>How a frame is executed (not what it shows: that is the snapshot).</summary>
public sealed record RenderOptions
{
    /// <summary>Worker threads; results are identical for any value.</summary>
    public int Threads { get; init; } = Environment.ProcessorCount;
    /// <summary>Rows integrated (Pass-1) and then shaded (Pass-2) together; bounds chain-buffer memory.</summary>
    public int RowsPerBand { get; init; } = 8;
    /// <summary>Segments kept per ray; a ray that produces more stops (termination Stopped).</summary>
    public int MaxSegmentsPerRay { get; init; } = 1 << 16;
    /// <summary>Run Pass-2 on the calling thread (Legacy backend: host physics engines are not thread-safe).</summary>
    public bool SerialPass2 { get; init; }
    /// <summary>Records chosen pixels' chains and hits when set.</summary>
    public Film.DebugOverlayBus? Overlay { get; init; }
    public CancellationToken Cancellation { get; init; }
    public IProgress<RenderProgress>? Progress { get; init; }
}
