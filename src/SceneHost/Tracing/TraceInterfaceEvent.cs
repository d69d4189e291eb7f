using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Optics;

namespace XPrimeRay.SceneHost.Tracing;

/// <summary>
/// One index-jump event of a traced ray: what happened, where (the end of segment <see cref="Segment"/>), the power
/// weight of the branch the ray followed there and of the branch it left (R for a refraction, 0 under total internal
/// reflection); the two add up to 1.
/// </summary>
public sealed record TraceInterfaceEvent(InterfaceEvent Event, int Segment, Double3 Position, double PathLength,
    double FollowedWeight, double OtherBranchWeight);
