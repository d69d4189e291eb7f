using System;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>
/// Profile laws f(u) and their exact derivatives df/du, u ∈ [0, 1] (charter §7.1 FieldCurves.Eval).
/// The definitions here are the reference for docs/SCENE_FORMAT.md.
/// </summary>
public static class FieldCurves
{
    /// <summary>f(u) for a curve law; <paramref name="dfdu"/> receives df/du.</summary>
    public static double Eval(FieldCurveType curve, double u, double a, double b, double c, out double dfdu)
    {
        switch (curve)
        {
            case FieldCurveType.Linear:
                dfdu = b;
                return a + b * u;
            case FieldCurveType.Polynomial:
                dfdu = b + 2 * c * u;
                return a + b * u + c * u * u;
            case FieldCurveType.Power:
            {
                double w = 1 - u;
                if (w <= 0) { dfdu = b == 1 ? -a : 0; return c; }
                double wb = Math.Pow(w, b);
                dfdu = -a * b * wb / w;
                return a * wb + c;
            }
            case FieldCurveType.Exponential:
            {
                double e = Math.Exp(-b * u);
                dfdu = -a * b * e;
                return a * e + c;
            }
            default:
                dfdu = 0;
                return 0;
        }
    }
}
