using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// Where a geodesic segment starts, as curved-hit refinement needs it to re-integrate the segment
/// (<see cref="GeodesicTransport{TMetric, TIntegrator}.Retrace{TSink}"/>): the chart state, the scene path length
/// there and the affine length of the segment.
/// </summary>
public readonly struct GeodesicSegmentStart
{
    public readonly RayState4 State;
    /// <summary>Scene arc length from the ray origin to the segment start.</summary>
    public readonly double PathLength;
    /// <summary>Δλ from the segment start to its end.</summary>
    public readonly double LambdaSpan;

    public GeodesicSegmentStart(in RayState4 state, double pathLength, double lambdaSpan)
    {
        State = state; PathLength = pathLength; LambdaSpan = lambdaSpan;
    }
}
