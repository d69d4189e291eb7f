using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Relativity.Geodesics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Wormholes;

/// <summary>
/// The coordinate atlas of one wormhole (charter §15.2): its chart (t, ℓ, θ, φ) covers both mouths' balls, ℓ &gt; 0 at
/// mouth A (side +1), ℓ &lt; 0 at mouth B (side −1); each universe's own coordinates are Euclidean outside the balls.
/// Implemented by structs and used through generic parameters.
/// </summary>
public interface IChartMap
{
    /// <summary>Chart point (t = 0) of a world position near the mouth on <paramref name="side"/> (in that mouth's universe).</summary>
    Vector4d WorldToChart(Double3 world, int side);

    /// <summary>World position of chart point <paramref name="x"/>, in the universe of its side (returned in <paramref name="side"/>).</summary>
    Double3 ChartToWorld(in Vector4d x, out int side);

    /// <summary>
    /// True when the chart path from <paramref name="from"/> to <paramref name="to"/> passes the throat ℓ = 0;
    /// <paramref name="side"/> receives the side it arrives on.
    /// </summary>
    bool IsThroatCrossing(in RayState4 from, in RayState4 to, out int side);

    /// <summary>
    /// The state in the chart of the destination mouth, whose own outside is ℓ &gt; 0: ℓ and k^ℓ change sign (an isometry
    /// for profiles even in ℓ, which all of ours are), θ, φ and the other components stay.
    /// </summary>
    RayState4 MapThroughThroat(in RayState4 state);
}
