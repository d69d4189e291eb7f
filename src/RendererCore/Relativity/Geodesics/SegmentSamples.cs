using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Geodesics;

/// <summary>
/// One emitted geodesic segment as the transport sampled it: the integrator's dense output at u = ¼, ½, ¾, 1 of the
/// emitted part θ ∈ [0, <see cref="Theta"/>] of the last accepted step (θ = u·Theta; Theta &lt; 1 for a last partial
/// step up to a disk crossing), and the scene points at u = 0, ¼, ½, ¾, 1 (A is the step start's, B = ToScene(S4.X)).
/// The states are held by reference (the caller's locals), so building one copies nothing; the start state, which
/// only the spherical and low-order cases need, is the integrator's Interpolate(0).
/// </summary>
public readonly ref struct SegmentSamples
{
    public readonly ref readonly RayState4 S1, S2, S3, S4;
    public readonly Double3 A, P1, P2, P3, B;
    public readonly double Theta;

    public SegmentSamples(in RayState4 s1, in RayState4 s2, in RayState4 s3, in RayState4 s4,
        Double3 a, Double3 p1, Double3 p2, Double3 p3, Double3 b, double theta)
    {
        S1 = ref s1; S2 = ref s2; S3 = ref s3; S4 = ref s4;
        A = a; P1 = p1; P2 = p2; P3 = p3; B = b; Theta = theta;
    }

    /// <summary>Length of the polyline through the five scene points (a lower bound of the path's arc length).</summary>
    public double PolylineLength() => (P1 - A).Length() + (P2 - P1).Length() + (P3 - P2).Length() + (B - P3).Length();

    /// <summary>The chart path x¹…x³ of the emitted part from <paramref name="s0"/>, exact when the dense output has degree ≤ 4 in θ.</summary>
    public BernsteinQuartic ChartPath(in RayState4 s0) =>
        BernsteinQuartic.FromQuarterSamples(Spatial(in s0.X), Spatial(in S1.X), Spatial(in S2.X), Spatial(in S3.X), Spatial(in S4.X));

    /// <summary>The spatial momentum k¹…k³ of the emitted part, likewise.</summary>
    public BernsteinQuartic ChartMomentum(in RayState4 s0) =>
        BernsteinQuartic.FromQuarterSamples(Spatial(in s0.K), Spatial(in S1.K), Spatial(in S2.K), Spatial(in S3.K), Spatial(in S4.K));

    /// <summary>The scene quartic through the five scene points (the chart path itself in a Cartesian chart).</summary>
    public BernsteinQuartic ScenePath() => BernsteinQuartic.FromQuarterSamples(A, P1, P2, P3, B);

    /// <summary>Components 1…3 of a chart 4-vector.</summary>
    public static Double3 Spatial(in Vector4d v) => new(v[1], v[2], v[3]);
}
