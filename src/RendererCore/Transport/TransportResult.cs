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
    /// <summary>Largest relative violation of the ray's constraint seen after a step (GRIN: | |p| − n | / n; 0 for vacuum flight).</summary>
    public double MaxConstraintDrift;
}
