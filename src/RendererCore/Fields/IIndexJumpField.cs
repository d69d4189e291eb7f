using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// A refractive-index field that knows the surfaces across which its n may jump (a field's support boundary where its
/// profile is not 0 at the edge, a cut lens profile). Each surface is the zero set of a level function, negative on its
/// inside, so the transport can find where a ray's step crosses one and locate the crossing on the curved path.
/// </summary>
public interface IIndexJumpField : IRefractiveIndexField
{
    /// <summary>
    /// The first surface (along the chord from <paramref name="a"/> to <paramref name="b"/>) whose level changes sign
    /// between them and across which n jumps: its id in <paramref name="surface"/>, its chord parameter in
    /// <paramref name="t"/> ∈ [0, 1]. False when no such surface lies between the two points.
    /// </summary>
    bool FirstJumpCrossing(Double3 a, Double3 b, out int surface, out double t);

    /// <summary>Level of <paramref name="surface"/> at <paramref name="p"/> (negative inside, 0 on it) and its world gradient.</summary>
    double JumpLevel(int surface, Double3 p, out Double3 gradient);
}
