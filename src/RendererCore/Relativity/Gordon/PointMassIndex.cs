using System;
using System.Globalization;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>Which effective index stands in for a point mass (downward bridge, docs/GORDON.md).</summary>
public enum PointMassIndexModel : byte
{
    /// <summary>n = 1 − 2Φ = 1 + 2M/r (first order in M/r; deflection 4M/b).</summary>
    WeakField = 0,
    /// <summary>
    /// n(ρ) = (1 + M/2ρ)³/(1 − M/2ρ), exact: isotropic Schwarzschild is conformally (−A dt² + B dx²) with
    /// n = √(B/A), so its null geodesics are this medium's rays in the isotropic radius ρ.
    /// </summary>
    IsotropicSchwarzschild = 1,
}

/// <summary>
/// Downward bridge: a static point mass M (G = c = 1) as an effective GRIN medium, an Expression field for
/// interactive preview.
/// </summary>
public static class PointMassIndex
{
    /// <summary>The index formula over the field's local r.</summary>
    public static string Formula(PointMassIndexModel model, double mass)
    {
        string m = R(mass);
        return model switch
        {
            PointMassIndexModel.WeakField => $"1 + 2*{m}/r",
            PointMassIndexModel.IsotropicSchwarzschild => $"(1 + {m}/(2*r))^3 / (1 - {m}/(2*r))",
            _ => throw new ArgumentOutOfRangeException(nameof(model)),
        };
    }

    /// <summary>n(r) evaluated directly (the formula's reference values).</summary>
    public static double Index(PointMassIndexModel model, double mass, double r) => model == PointMassIndexModel.WeakField
        ? 1 + 2 * mass / r
        : Math.Pow(1 + mass / (2 * r), 3) / (1 - mass / (2 * r));

    /// <summary>
    /// A spherical Expression field of radius <paramref name="supportRadius"/> centred at <paramref name="center"/>.
    /// Beyond the support n = 1, so n jumps by n(R) − 1 ≈ 2M/R there (rays crossing it see an index offset of that
    /// order); <paramref name="continuous"/> subtracts n(R) − 1 inside instead, keeping n continuous at the price of
    /// the same relative offset. The isotropic index needs R &gt; M/2 and is singular at ρ = M/2 (the horizon).
    /// </summary>
    public static FieldSourceDesc Field(PointMassIndexModel model, double mass, double supportRadius, Double3 center = default,
        bool continuous = false, string path = "fields/point-mass")
    {
        if (!(mass > 0)) throw new ArgumentOutOfRangeException(nameof(mass), "mass must be > 0");
        if (!(supportRadius > mass / 2)) throw new ArgumentOutOfRangeException(nameof(supportRadius), "support radius must exceed M/2");
        string formula = Formula(model, mass);
        if (continuous) formula = $"{formula} - {R(Index(model, mass, supportRadius) - 1)}";
        return new FieldSourceDesc
        {
            Path = path,
            Shape = FieldShapeType.SphereRadial,
            Curve = FieldCurveType.Expression,
            Expression = formula,
            ROuter = supportRadius,
            WorldFromLocal = Affine3.Translation(center),
        };
    }

    /// <summary>The ten components of isotropic Schwarzschild in Cartesian (t, x, y, z), for <c>ExpressionMetric</c>.</summary>
    public static string[] IsotropicMetricComponents(double mass)
    {
        string m = R(mass), rho = "sqrt(x^2 + y^2 + z^2)";
        string psi = $"(1 + {m}/(2*{rho}))";
        string gtt = $"-((1 - {m}/(2*{rho})) / {psi})^2", gxx = $"{psi}^4";
        return [gtt, "0", "0", "0", gxx, "0", "0", gxx, "0", gxx];
    }

    private static string R(double v) => v.ToString("R", CultureInfo.InvariantCulture);
}
