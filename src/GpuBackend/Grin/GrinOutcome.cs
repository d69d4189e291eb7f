using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Grin;

/// <summary>
/// A GRIN ray's <see cref="TransportResult"/> as the kernel writes it (blittable: no bool), holding the fields the GRIN
/// transport sets; the emitter fields (disk, g, universe) stay at their defaults in Tier 0. Tests compare every field of the
/// round-tripped result with the CPU's, so a field the transport starts setting cannot be dropped here unnoticed.
/// </summary>
public struct GrinOutcome : IChainOutcome
{
    public RayState3 Final;
    public double MaxConstraintDrift, InterfaceLoss;
    public int Steps, Segments, RejectedSteps, CappedRadiusBounds, InterfaceEvents;
    public int Termination;

    public readonly int SegmentCount => Segments;

    public static GrinOutcome Of(in TransportResult r) => new()
    {
        Final = r.Final, MaxConstraintDrift = r.MaxConstraintDrift, InterfaceLoss = r.InterfaceLoss,
        Steps = r.Steps, Segments = r.Segments, RejectedSteps = r.RejectedSteps, CappedRadiusBounds = r.CappedRadiusBounds,
        InterfaceEvents = r.InterfaceEvents, Termination = (int)r.Termination,
    };

    public readonly TransportResult ToTransportResult() => new()
    {
        Termination = (TerminationCode)Termination, Final = Final, MaxConstraintDrift = MaxConstraintDrift, InterfaceLoss = InterfaceLoss,
        Steps = Steps, Segments = Segments, RejectedSteps = RejectedSteps, CappedRadiusBounds = CappedRadiusBounds, InterfaceEvents = InterfaceEvents,
    };
}
