using XPrimeRay.RendererCore.Fields;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Transport.Grin;

/// <summary>
/// The ray equation d/ds(n dx/ds) = ∇n written in σ with ds = n dσ: dx/dσ = p, dp/dσ = n∇n = ∇(n²/2),
/// ds/dσ = |p|. This is Hamilton's equations for H = (|p|² − n²)/2 = 0, separable into T(p) + V(x), so
/// Störmer–Verlet is symplectic on it; s = ∫|p| dσ is exactly the Euclidean arc length of the solution.
/// </summary>
public struct GrinRaySystem<TField> : IOdeSystem<GrinState> where TField : struct, IRefractiveIndexField
{
    private readonly TField _field;

    public GrinRaySystem(TField field) { _field = field; }

    public readonly TField Field => _field;

    public readonly GrinState Derivative(in GrinState y)
    {
        double n = _field.IndexAt(y.X, out var g);
        return new GrinState(y.P, g * n, y.P.Length());
    }
}
