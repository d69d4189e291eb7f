using System.Collections.Generic;
using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Scene.MetricParameters;

/// <summary>The observer whose rest frame the camera (or a traced ray's launch) sees with: the "observer" object.</summary>
public static class ObserverParameters
{
    public static readonly MetricParameterGroup Group = new("observer", "observer", "the observer",
        "Whose rest frame the camera sees with.", _ => true, m => m);

    public static readonly MetricParameter Kind = MetricParameter.Choice("kind", "observer kind",
        [ObserverKind.Static, ObserverKind.Zamo, ObserverKind.Circular],
        "static (at rest; outside the ergosphere only), zamo (zero angular momentum) or circular (a prograde Keplerian "
        + "orbit about the spin axis: aberration).",
        m => m.Observer, (m, v) => m with { Observer = v }, lowerCase: true) with { Group = Group, FlatName = "observer" };

    public static readonly MetricParameter OrbitRadius = MetricParameter.Number("orbitRadius", NumberRange.NonNegative,
        "The orbit radius that sets the circular observer's Keplerian angular velocity (0: the camera's own orbital radius).",
        m => m.OrbitRadius, (m, v) => m with { OrbitRadius = v })
        with { Group = Group, FlatName = "orbitRadius", Condition = new MetricCondition(Kind, "circular") };

    public static IReadOnlyList<MetricParameter> All { get; } = [Kind, OrbitRadius];
}
