using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>Flat spacetime in Cartesian (t, x, y, z): η = diag(−1, 1, 1, 1); scene position = (x, y, z).</summary>
public readonly struct MinkowskiMetric : IMetricField
{
    public MetricChart Chart => MetricChart.Cartesian;
    public void Metric(in Vector4d x, out Metric4 g) => g = Metric4.Minkowski();
    public void InverseMetric(in Vector4d x, out Metric4 inverse) => inverse = Metric4.Minkowski();

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        g = Metric4.Minkowski(); inverse = g; dg = default;
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma) => gamma = default;
    public Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k) => default;
    public double HorizonRadius => 0;
    public bool IsInsideHorizon(in Vector4d x, double margin) => false;

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return new Double3(x[1], x[2], x[3]);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, -x[2], x[1], 0);
    public double OrbitalRadius(in Vector4d x) => Math.Sqrt(x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
    /// <summary>0: integrated like any other metric, so Minkowski stays a check of the geodesic machinery against Tier 0.</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    public double KeplerianAngularVelocity(double r) => 0;

    /// <summary>Not a spherical-type chart: the scene position is (x, y, z) itself.</summary>
    /// <remarks>All three bounds are NaN (the envelope never asks a Cartesian chart; were it to, the NaN bound would end the ray as a
    /// numerical failure). Not an exception, so GPU kernels, which cannot throw, compile the shared envelope code.</remarks>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        radius = slope = bend = double.NaN;
}
