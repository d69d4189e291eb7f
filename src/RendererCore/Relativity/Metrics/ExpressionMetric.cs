using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Relativity.Charts;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;
using XPrimeRay.RendererCore.Scene.MetricParameters;

namespace XPrimeRay.RendererCore.Relativity.Metrics;

/// <summary>
/// A user metric on the Cartesian chart (t, x, y, z): ten formulas g_μν(t, x, y, z), compiled by
/// <see cref="ExpressionCompiler"/> into value-plus-exact-gradient kernels, so Γ is exact (no finite
/// differences) and follows from <see cref="GeodesicMath"/>; the inverse is numerical (adjugate).
/// Scene position = (x, y, z). A horizon can be declared as a coordinate sphere √(x² + y² + z²) = radius.
/// Each evaluation calls ten compiled delegates: slower than the built-in metrics, meant for exploration.
/// </summary>
public readonly struct ExpressionMetric : IMetricField
{
    /// <summary>Variable order of every component formula.</summary>
    public static IReadOnlyList<string> Variables => ExpressionParameters.Variables;

    private readonly CompiledFunction[] _components;
    private readonly double _horizonRadius;

    /// <summary>
    /// Formulas for g_tt, g_tx, g_ty, g_tz, g_xx, g_xy, g_xz, g_yy, g_yz, g_zz (the packed order of
    /// <see cref="SymmetricIndex"/>).
    /// </summary>
    /// <exception cref="ExpressionException">A formula does not parse.</exception>
    public ExpressionMetric(IReadOnlyList<string> components, double horizonRadius = 0)
    {
        ArgumentNullException.ThrowIfNull(components);
        if (components.Count != 10) throw new ArgumentException("need exactly 10 metric components", nameof(components));
        if (!(horizonRadius >= 0)) throw new ArgumentOutOfRangeException(nameof(horizonRadius));
        _components = new CompiledFunction[10];
        for (int i = 0; i < 10; i++) _components[i] = ExpressionCompiler.Compile(components[i], Variables);
        _horizonRadius = horizonRadius;
    }

    public MetricChart Chart => MetricChart.Cartesian;
    public double HorizonRadius => _horizonRadius;

    public bool IsInsideHorizon(in Vector4d x, double margin) =>
        _horizonRadius > 0 && x[1] * x[1] + x[2] * x[2] + x[3] * x[3] <= Square(_horizonRadius * (1 + margin));

    private static double Square(double v) => v * v;

    public Double3 ToScene(in Vector4d x, out int side)
    {
        side = 1;
        return new Double3(x[1], x[2], x[3]);
    }

    public void Metric(in Vector4d x, out Metric4 g)
    {
        Span<double> v = [x[0], x[1], x[2], x[3]];
        Span<double> partials = stackalloc double[4];
        g = default;
        for (int p = 0; p < 10; p++) g.C[p] = _components[p].Evaluate(v, partials);
    }

    public void InverseMetric(in Vector4d x, out Metric4 inverse)
    {
        Metric(in x, out Metric4 g);
        if (!g.TryInverse(out inverse)) inverse = NotANumber();
    }

    /// <summary>What a singular metric yields: NaNs, so a transport stops with a numerical failure.</summary>
    private static Metric4 NotANumber()
    {
        Metric4 m = default;
        for (int p = 0; p < 10; p++) m.C[p] = double.NaN;
        return m;
    }

    public void MetricDerivatives(in Vector4d x, out Metric4 g, out Metric4 inverse, out MetricDerivative4 dg)
    {
        Span<double> v = [x[0], x[1], x[2], x[3]];
        Span<double> partials = stackalloc double[4];
        g = default;
        dg = default;
        for (int p = 0; p < 10; p++)
        {
            g.C[p] = _components[p].Evaluate(v, partials);
            for (int a = 0; a < 4; a++) dg[a, p] = partials[a];
        }
        if (!g.TryInverse(out inverse)) inverse = NotANumber();
    }

    public void Christoffel(in Vector4d x, out Christoffel4 gamma)
    {
        MetricDerivatives(in x, out _, out Metric4 inverse, out MetricDerivative4 dg);
        GeodesicMath.Christoffel(in inverse, in dg, out gamma);
    }

    public Vector4d GeodesicAcceleration(in Vector4d x, in Vector4d k)
    {
        MetricDerivatives(in x, out _, out Metric4 inverse, out MetricDerivative4 dg);
        return GeodesicMath.Acceleration(in inverse, in dg, in k);
    }

    public Vector4d AxialKillingVector(in Vector4d x) => new(0, -x[2], x[1], 0);
    public double OrbitalRadius(in Vector4d x) => Math.Sqrt(x[1] * x[1] + x[2] * x[2] + x[3] * x[3]);
    /// <summary>0: never treated as flat (vacuum shortcuts are for Gordon media).</summary>
    public double FlatRunLength(in Vector4d x, in Vector4d k) => 0;

    public double KeplerianAngularVelocity(double r) => 0;

    /// <summary>Not a spherical-type chart: the scene position is (x, y, z) itself.</summary>
    /// <exception cref="NotSupportedException">Always.</exception>
    public void SceneRadiusBounds(double lo, double hi, out double radius, out double slope, out double bend) =>
        throw new NotSupportedException("a Cartesian chart has no radial scene map; its envelope uses the chart path itself");
}
