using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// What <see cref="GeodesicLaneStepper{T}.Segment"/> gives each lane for its whole last step: the dense-output point at θ = ¾
/// (the escape test's "before end"), the polyline length through the five samples and the segment's RadiusBound.
/// </summary>
public struct LaneSegment<T> where T : struct, IDoubleLanes<T>
{
    public T Q3X, Q3Y, Q3Z, Polyline, Radius;
}
