using XPrimeRay.GpuBackend.Chains;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Transport;

namespace XPrimeRay.GpuBackend.Kernels;

/// <summary>
/// What one camera ray ended in, as a kernel writes it (blittable: flags are bytes): the fields of
/// <see cref="TransportResult"/> that shading, AOVs and statistics read.
/// </summary>
public struct RayOutcome : IChainOutcome
{
    public Double3 FinalPosition, FinalDirection;
    public double PathLength, DiskRadius, FrequencyRatio, MaxConstraintDrift, DiskTime, DiskAngularVelocity;
    public int Steps, Segments, RejectedSteps, Universe;
    public byte Termination, HitDisk;

    public readonly int SegmentCount => Segments;

    /// <summary>The outcome of a geodesic transport result.</summary>
    public static RayOutcome Of(in GeodesicResult g)
    {
        ref readonly TransportResult r = ref g.Transport;
        return new RayOutcome
        {
            FinalPosition = r.Final.Position, FinalDirection = r.Final.Direction, PathLength = r.Final.PathLength,
            DiskRadius = r.DiskRadius, FrequencyRatio = r.FrequencyRatio, MaxConstraintDrift = r.MaxConstraintDrift,
            DiskTime = r.DiskTime, DiskAngularVelocity = r.DiskAngularVelocity,
            Steps = r.Steps, Segments = r.Segments, RejectedSteps = r.RejectedSteps, Universe = r.Universe,
            Termination = (byte)r.Termination, HitDisk = r.HitDisk ? (byte)1 : (byte)0,
        };
    }

    /// <summary>Back to the CPU's result type, for the shared shading.</summary>
    public readonly TransportResult ToTransportResult() => new()
    {
        Termination = (TerminationCode)Termination,
        Final = new RayState3 { Position = FinalPosition, Direction = FinalDirection, PathLength = PathLength }, // fields as computed: no re-normalisation
        Steps = Steps, Segments = Segments, RejectedSteps = RejectedSteps, MaxConstraintDrift = MaxConstraintDrift,
        Universe = Universe, HitDisk = HitDisk != 0, DiskRadius = DiskRadius, FrequencyRatio = FrequencyRatio,
        DiskTime = DiskTime, DiskAngularVelocity = DiskAngularVelocity,
    };
}
