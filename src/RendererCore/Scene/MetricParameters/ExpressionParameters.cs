using System;
using System.Collections.Generic;

namespace XPrimeRay.RendererCore.Scene.MetricParameters;

/// <summary>A metric of ten user formulas g_μν(t, x, y, z) on the Cartesian chart, with an optional spherical horizon.</summary>
public static class ExpressionParameters
{
    /// <summary>Variable order of every component formula: the coordinates of the Cartesian chart.</summary>
    public static readonly IReadOnlyList<string> Variables = ["t", "x", "y", "z"];

    public static readonly MetricParameter Components = MetricParameter.Formulas("components", 10, Variables,
        "g_tt, g_tx, g_ty, g_tz, g_xx, g_xy, g_xz, g_yy, g_yz, g_zz as formulas of t, x, y, z (the GRIN expression syntax).",
        m => m.Components, (m, v) => m with { Components = v });

    public static readonly MetricParameter HorizonRadius = MetricParameter.Number("horizonRadius", NumberRange.NonNegative,
        "A horizon as the coordinate sphere of this radius (0: none).", m => m.HorizonRadius, (m, v) => m with { HorizonRadius = v });

    public static MetricDeclaration Declaration { get; } =
        new(MetricKind.Expression, [Components, HorizonRadius, .. SharedParameters.WithHorizon], CrossCheck);

    private static IEnumerable<MetricProblem> CrossCheck(MetricDesc m, Func<MetricParameter, string> name)
    {
        if (m.Components is null or { Count: 0 })
            yield return new MetricProblem(Components, $"an Expression metric needs {name(Components)}",
                "give 10 formulas: " + Components.Meaning, [Components]);
    }
}
