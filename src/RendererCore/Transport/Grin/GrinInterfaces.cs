using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Optics;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// Index jumps inside the GRIN transport: locating where a step's curved path crosses a jump surface, and the ray's
/// fate there (Snell refraction with its unpolarised Fresnel weight, or total internal reflection).
/// </summary>
internal static class GrinInterfaces
{
    /// <summary>
    /// A located crossing lies within this distance of its surface, relative to 1 + |x| (world units): the distance is
    /// |level| / |∇level|, exact for spheres and box faces up to the local map's rounding (~1e-16 relative), so 1e-12
    /// leaves a margin of 10⁴ over rounding.
    /// </summary>
    public const double LocateTolerance = 1e-12;

    /// <summary>
    /// The two indices are read this far (relative to 1 + |x|) on either side of the surface, and after an event the ray
    /// restarts this far off it on the side it leaves into: 10× the location tolerance, so every such point is on its
    /// own side. The restart point is moved along the outgoing ray, not across it, so the ray keeps its line.
    /// </summary>
    public const double SideOffset = 1e-11;

    /// <summary>Below this |cos| between the outgoing ray and the normal the restart moves along the normal instead (grazing rays).</summary>
    private const double GrazingCosine = 1e-3;

    /// <summary>Secant/bisection iterations at most when locating a crossing (each one integration step).</summary>
    private const int MaxLocateIterations = 80;

    /// <summary>
    /// The state where the path of the σ-step <paramref name="h"/> from <paramref name="y"/> crosses
    /// <paramref name="surface"/>: the step is retaken at θ·h, θ ∈ (0, 1], by the Illinois variant of regula falsi on the
    /// surface's level (the bracket [0, 1] holds the sign change, so it converges), starting from the chord's crossing
    /// parameter <paramref name="chordT"/>, until the point is within <see cref="LocateTolerance"/> of the surface.
    /// </summary>
    public static GrinState Locate<TField, TIntegrator>(in TField field, ref TIntegrator integrator, ref GrinRaySystem<TField> system,
        in GrinState y, in GrinState end, double h, int surface, double chordT, double tolerance)
        where TField : struct, IIndexJumpField
        where TIntegrator : struct, IIntegrator<GrinState>
    {
        double lo = 0, hi = 1;
        double fLo = field.JumpLevel(surface, y.X, out _), fHi = field.JumpLevel(surface, end.X, out _);
        double theta = ScalarMath.Clamp(chordT, 1e-6, 1 - 1e-6);
        GrinState best = end;
        int side = 0;
        for (int k = 0; k < MaxLocateIterations; k++)
        {
            GrinState trial = integrator.Step(ref system, in y, theta * h, tolerance, tolerance, out _);
            double f = field.JumpLevel(surface, trial.X, out Double3 grad);
            best = trial;
            double gl = grad.Length();
            if (!(gl > 0) || Math.Abs(f) <= LocateTolerance * (1 + trial.X.Length()) * gl) break;
            if ((f < 0) == (fLo < 0))
            {
                lo = theta; fLo = f;
                if (side == -1) fHi *= 0.5; // Illinois: halve the stale end so the bracket shrinks from both sides
                side = -1;
            }
            else
            {
                hi = theta; fHi = f;
                if (side == 1) fLo *= 0.5;
                side = 1;
            }
            theta = (lo * fHi - hi * fLo) / (fHi - fLo);
            if (!(theta > lo && theta < hi)) theta = 0.5 * (lo + hi);
            if (hi - lo <= 1e-16) break;
        }
        return best;
    }

    /// <summary>
    /// What the ray does where it meets <paramref name="surface"/> at <paramref name="x"/> travelling along unit
    /// <paramref name="d"/>, arriving from the side of <paramref name="from"/>: n₁ and n₂ are read just off the surface
    /// on either side (so overlapping fields add up), and the ray follows the transmitted branch with weight T, or
    /// reflects totally. <see cref="InterfaceEvent.None"/> where n does not jump there after all (|n₂ − n₁| ≤
    /// <see cref="FieldSystem.JumpThreshold"/>). <paramref name="xOut"/> is the restart point just off the surface on the
    /// side the ray leaves into.
    /// </summary>
    public static InterfaceEvent Cross<TField>(in TField field, int surface, Double3 x, Double3 from, Double3 d,
        out Double3 xOut, out Double3 dOut, out double weight, out double otherWeight)
        where TField : struct, IIndexJumpField
    {
        field.JumpLevel(surface, x, out Double3 grad);
        Double3 normal = grad.Normalized();
        double side = field.JumpLevel(surface, from, out _) < 0 ? -1 : 1;
        double eps = SideOffset * (1 + x.Length());
        Double3 incoming = x + normal * (side * eps), beyond = x - normal * (side * eps);
        double n1 = field.IndexAt(incoming, out _), n2 = field.IndexAt(beyond, out _);
        xOut = x; dOut = d; weight = 1; otherWeight = 0;
        if (Math.Abs(n2 - n1) <= FieldSystem.JumpThreshold || !(n1 > 0) || !(n2 > 0)) return InterfaceEvent.None;
        InterfaceEvent e = Interface.FollowTransmitted(d, normal, n1, n2, out dOut, out weight, out otherWeight);
        // Along the outgoing ray far enough to be SideOffset off the surface (its normal part is |dOut·n|).
        double cosOut = Math.Abs(Double3.Dot(dOut, normal));
        xOut = cosOut > GrazingCosine ? x + dOut * (eps / cosOut) : e == InterfaceEvent.Refract ? beyond : incoming;
        return e;
    }
}
