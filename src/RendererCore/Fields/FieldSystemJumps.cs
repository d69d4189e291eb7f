using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Where the snapshot's n jumps: each enabled field is cut off at its support radius ρ = rOuter (ρ = |q| for a
/// SphereRadial field, |q|∞ for a BoxVolume), so wherever its δn is not 0 at that edge n jumps across the surface
/// ρ(q) = rOuter. Surface ids are field indices; the level is ρ(q) − rOuter in the field's local units
/// (<see cref="FieldJumpEvaluation"/>).
/// </summary>
public readonly partial struct FieldSystem
{
    /// <summary>
    /// Jumps of |δn| at most this are passed through as if n were continuous: the ray's direction changes by less than
    /// about this many radians (away from grazing) and the Fresnel reflectance is below its square.
    /// </summary>
    public const double JumpThreshold = 1e-12;

    /// <inheritdoc />
    public bool FirstJumpCrossing(Double3 a, Double3 b, out int surface, out double t) =>
        FieldJumpEvaluation.FirstJumpCrossing(Table, a, b, out surface, out t);

    /// <inheritdoc />
    public double JumpLevel(int surface, Double3 p, out Double3 gradient) => FieldJumpEvaluation.JumpLevel(Table, surface, p, out gradient);

    /// <summary>
    /// The largest |δn| of field <paramref name="i"/> just inside its support's edge, sampled at the 26 directions of
    /// the cube's faces, edges and corners (exact for the radial curves, whose value is the same all along the edge; a
    /// sample for Expression fields and y-slabs); 0 where n reaches the edge continuously.
    /// </summary>
    public double EdgeJump(int i) => FieldJumpEvaluation.EdgeJump(Table, i);
}
