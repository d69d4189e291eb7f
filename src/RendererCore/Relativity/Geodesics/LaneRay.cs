using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// What the scalar transport loop keeps in locals for one ray, kept per lane by the lane-parallel loop: the result so far,
/// the state, the scene point, path length, step proposal and trial, scene speed, null drift, the reference frequency,
/// counters and the controller's rejection state.
/// </summary>
internal struct LaneRay
{
    public GeodesicResult Result;
    public RayState4 Y;
    public Double3 A;
    /// <summary>|A|, read by the radius cap, the inward-step prediction and the escape test (one square root per step instead of three).</summary>
    public double ARadius;
    public double Traveled, H, Trial, Speed, Drift, ObserverFrequency, StartTime;
    public int Steps, Segments, Rejected, Rejections, Side;
    /// <summary>Active: the lane holds a ray; Forced: the trial is the controller's last-resort minimum step; NeedsSlope: f(y) is not in the lane's first stage.</summary>
    public bool Active, Forced, NeedsSlope;
}

/// <summary>Eight <see cref="LaneRay"/>s, the widest lane count (AVX-512 doubles), on the stack.</summary>
[InlineArray(8)]
internal struct LaneRays
{
    private LaneRay _first;
}
