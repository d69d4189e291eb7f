using System.Runtime.CompilerServices;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// What the scalar GRIN loop keeps in locals for one ray, kept per lane by <see cref="GrinLaneTransport"/>: the result so
/// far, the ray where the outer loop stands (position, direction, path length), the state inside a medium, the open
/// segment, the step proposal and the controller's bounds and rejection state of this pass through the medium.
/// </summary>
internal struct GrinLaneRay
{
    public TransportResult Result;
    public Double3 X, D;
    public double S;
    public GrinState Y;
    public Double3 SegA, SegD;
    public double SegS, SegK;
    public int StepsInSeg;
    /// <summary>The σ-step to try next (the scalar loop's hSigmaNext; 0: none yet) and the one being tried.</summary>
    public double HNext, Trial;
    /// <summary>The controller's σ-step bounds for this pass (the settings' bounds over the index at entry).</summary>
    public double MinStep, MaxStep;
    public int Rejections;
    /// <summary>Active: the lane holds a ray; Forced: the trial is the controller's last-resort minimum step; NeedsSlope: f(y) is not in the lane's first stage.</summary>
    public bool Active, Forced, NeedsSlope;
}

/// <summary>Eight <see cref="GrinLaneRay"/>s, the widest lane count (AVX-512 doubles), on the stack.</summary>
[InlineArray(8)]
internal struct GrinLaneRays
{
    private GrinLaneRay _first;
}
