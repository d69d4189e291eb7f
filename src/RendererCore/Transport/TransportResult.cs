namespace XPrimeRay.RendererCore.Transport;

/// <summary>Per-ray diagnostics of one <see cref="IRayTransport"/> advance.</summary>
public struct TransportResult
{
    public TerminationCode Termination;
    /// <summary>Final state (position, unit direction, path length).</summary>
    public RayState3 Final;
    public int Steps;
    public int Segments;
    /// <summary>Adaptive steps rejected by the error controller.</summary>
    public int RejectedSteps;
}
