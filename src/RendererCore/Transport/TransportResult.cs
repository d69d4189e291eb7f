namespace XPrimeRay.RendererCore.Transport;

/// <summary>
/// Per-ray diagnostics of one <see cref="IRayTransport"/> advance, and what the ray ended in: everything Pass-2 and
/// shading need besides the chain, for every tier (a flat transport leaves the emitter fields at their defaults).
/// </summary>
public struct TransportResult
{
    public TerminationCode Termination;
    /// <summary>Final state (position, unit direction, path length).</summary>
    public RayState3 Final;
    public int Steps;
    public int Segments;
    /// <summary>Adaptive steps rejected by the error controller.</summary>
    public int RejectedSteps;
    /// <summary>Segments whose curvature bound was infinite (∇n unbounded, e.g. a pole of an index formula), so their
    /// RadiusBound is the curvature-free arc-length bound (<see cref="EnvelopeBound.ArcLengthRadius"/>).</summary>
    public int CappedRadiusBounds;
    /// <summary>Largest relative violation of the ray's constraint seen after a step (GRIN: | |p| − n | / n; 0 for vacuum flight).</summary>
    public double MaxConstraintDrift;
    /// <summary>The universe the ray ended in (see <see cref="RaySeg.Universe"/>): which sky an escaped ray sees.</summary>
    public int Universe;
    /// <summary>
    /// The ray ended on the transport's own emitter, a metric scene's thin disk (<see cref="Termination"/> is
    /// <see cref="TerminationCode.Hit"/>, <see cref="Final"/> is the crossing), at orbital radius <see cref="DiskRadius"/>.
    /// </summary>
    public bool HitDisk;
    public double DiskRadius;
    /// <summary>
    /// Where <see cref="HitDisk"/>: the chart's coordinate time at the crossing less the launch's, t_disk − t_launch (camera
    /// rays are traced back in time, so this is minus the light travel time), and Ω = dφ/dt of the disk's Keplerian orbit
    /// at <see cref="DiskRadius"/> (<see cref="XPrimeRay.RendererCore.Relativity.Metrics.IMetricField.KeplerianAngularVelocity"/>). What a disk pattern
    /// turns with (<see cref="Film.Relativistic.DiskPattern"/>); 0 elsewhere.
    /// </summary>
    public double DiskTime;
    public double DiskAngularVelocity;
    /// <summary>
    /// g = ν_obs/ν_emit of what the ray ended on: the disk's emitter when <see cref="HitDisk"/>, a static emitter at
    /// infinity (the sky) when it escaped. NaN where the emitter cannot exist (a disk orbit that is not timelike);
    /// 0 when the transport has no notion of frequency (Tiers 0–1): no shift.
    /// </summary>
    public double FrequencyRatio;
    /// <summary>Index jumps the ray met and refracted or reflected at (GRIN transport; 0 elsewhere).</summary>
    public int InterfaceEvents;
    /// <summary>
    /// Fraction of the ray's power left on the branches it did not follow at index jumps (the Fresnel reflections of
    /// refracted rays): what arrives along the ray is 1 − InterfaceLoss of what left its end. 0 without interfaces.
    /// </summary>
    public double InterfaceLoss;

    /// <summary>The power weight 1 − <see cref="InterfaceLoss"/> of the followed branch.</summary>
    public readonly double Throughput => 1 - InterfaceLoss;
}
