using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// A spacetime metric on one chart, with signature (−, +, +, +). Implemented by structs and used through
/// generic parameters (<c>where TMetric : struct, IMetricField</c>) so every call is specialised and inlined.
/// </summary>
public interface IMetricField
{
    /// <summary>The chart x^μ lives in (and so the map to scene coordinates).</summary>
    MetricChart Chart { get; }

    /// <summary>g_μν at <paramref name="x"/>.</summary>
    void Metric(in Vector4d x, out Metric4 g);

    /// <summary>g^μν at <paramref name="x"/> (closed form where the metric has one).</summary>
    void InverseMetric(in Vector4d x, out Metric4 inverse);

    /// <summary>g_μν, g^μν and the exact first partials ∂_α g_μν together (they share most of the work).</summary>
    void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg);

    /// <summary>Γ^μ_αβ at <paramref name="x"/>.</summary>
    void Christoffel(in Vector4d x, out Christoffel4 gamma);

    /// <summary>The geodesic right-hand side d²x^μ/dλ² = −Γ^μ_αβ k^α k^β.</summary>
    Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k);

    /// <summary>
    /// Outer horizon radius in the chart's radial measure (Boyer–Lindquist/Schwarzschild r), or 0 when there is
    /// no horizon.
    /// </summary>
    double HorizonRadius { get; }

    /// <summary>
    /// True when x is within the horizon grown by the relative safety <paramref name="margin"/>: r ≤ r₊(1 + margin), capped
    /// at nine tenths of the way to the prograde photon orbit where the metric knows it (Schwarzschild, Kerr:
    /// <see cref="HorizonStop"/>); always false without a horizon.
    /// </summary>
    bool IsInsideHorizon(in Vector4d x, double margin);

    /// <summary>
    /// The scene's Euclidean position of chart point x, and which copy of ℝ³ it lies in (+1, or −1 for the
    /// far side of a wormhole).
    /// </summary>
    Double3 ToScene(in Vector4d x, out int side);

    /// <summary>
    /// The rotational Killing vector ξ_φ (rotation about the scene's +z axis) at x, in chart components:
    /// (0, −y, x, 0) in Cartesian charts, (0, 0, 0, 1) in spherical ones. Zero on the axis.
    /// </summary>
    Vector4d AxialKillingVector(in Vector4d x);

    /// <summary>
    /// The radius disks and circular orbits are measured in: Boyer–Lindquist r (Kerr in either chart),
    /// Schwarzschild r, the areal radius r(ℓ) of a wormhole, the Euclidean |x| of other Cartesian charts.
    /// </summary>
    double OrbitalRadius(in Vector4d x);

    /// <summary>
    /// Scene length the ray at <paramref name="x"/> moving along <paramref name="k"/> may fly in a straight line
    /// because the metric is exactly flat there and up to that point (Cartesian charts only; +∞: flat from here on).
    /// 0 when that is not known, which makes the transport integrate as usual. Gordon media report the distance to
    /// the next medium's support box, so light crosses the space between media in one exact segment. The transport
    /// runs no disk or horizon test over such a run (and uses none while a disk is enabled).
    /// </summary>
    double FlatRunLength(in Vector4d x, in Vector4d k);

    /// <summary>
    /// Spherical-type charts (scene position R(x¹)·(sin x² cos x³, sin x² sin x³, cos x²)): upper bounds over
    /// x¹ ∈ [<paramref name="lo"/>, <paramref name="hi"/>] of R (<paramref name="radius"/>), |dR/dx¹|
    /// (<paramref name="slope"/>) and |d²R/dx¹²| (<paramref name="bend"/>), for the envelope of geodesic segments
    /// (<see cref="GeodesicEnvelope"/>). R = r in a Spherical chart, r(ℓ) on a wormhole.
    /// </summary>
    /// <remarks>A Cartesian chart has no radial map and reports NaN for all three.</remarks>
    void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend);

    /// <summary>
    /// Ω = dφ/dt of a prograde circular equatorial geodesic at orbital radius r (Kerr:
    /// √M/(r^{3/2} + a√M)); 0 where the metric has no such orbits or no mass parameter.
    /// </summary>
    double KeplerianAngularVelocity(double r);
}
