using XPrimeRay.RendererCore.Relativity;
using XPrimeRay.RendererCore.Relativity.Metrics;
using XPrimeRay.RendererCore.Relativity.Tensors;

namespace XPrimeRay.RendererCore.Relativity.Tensors;

/// <summary>
/// Metric-independent formulas shared by every <see cref="IMetricField"/>: Christoffels, geodesic
/// acceleration and the Hamiltonian force, all from g^μν and the first partials ∂_α g_μν.
/// </summary>
public static class GeodesicMath
{
    /// <summary>Γ^μ_αβ = g^μν · ½(∂_α g_νβ + ∂_β g_να − ∂_ν g_αβ).</summary>
    public static void Christoffel(in Metric4 inverse, in MetricDerivative4 dg, out Christoffel4 gamma)
    {
        Packed40 lowered = default;
        for (int nu = 0; nu < 4; nu++)
            for (int a = 0; a < 4; a++)
                for (int b = a; b < 4; b++)
                    lowered[nu * 10 + SymmetricIndex.Of(a, b)] = 0.5 * (dg[a, nu, b] + dg[b, nu, a] - dg[nu, a, b]);
        gamma = default;
        for (int mu = 0; mu < 4; mu++)
            for (int p = 0; p < 10; p++)
            {
                double s = 0;
                for (int nu = 0; nu < 4; nu++) s += inverse[mu, nu] * lowered[nu * 10 + p];
                gamma.C[mu * 10 + p] = s;
            }
    }

    /// <summary>
    /// −Γ^μ_αβ k^α k^β without forming Γ: with A_ν = ∂_α g_νβ k^α k^β and B_ν = ∂_ν g_αβ k^α k^β,
    /// Γ_ναβ k^α k^β = A_ν − B_ν/2, then raise with g^μν (about a third of the work of the full Γ).
    /// </summary>
    public static Vector4d Acceleration(in Metric4 inverse, in MetricDerivative4 dg, in Vector4d k)
    {
        Vector4d lowered = default;
        for (int nu = 0; nu < 4; nu++)
        {
            double a = 0;
            for (int alpha = 0; alpha < 4; alpha++)
            {
                double row = 0;
                for (int beta = 0; beta < 4; beta++) row += dg[alpha, nu, beta] * k[beta];
                a += k[alpha] * row;
            }
            lowered[nu] = a - 0.5 * dg.Norm(nu, in k);
        }
        Vector4d r = inverse.Apply(in lowered);
        return r * -1.0;
    }

    /// <summary>
    /// Hamiltonian force for H = ½ g^μν p_μ p_ν: dp_μ/dλ = −∂_μ H = ½ ∂_μ g_αβ k^α k^β with k = g⁻¹p,
    /// using ∂g^μν = −g^μα ∂g_αβ g^βν.
    /// </summary>
    public static Vector4d HamiltonianForce(in MetricDerivative4 dg, in Vector4d k) =>
        new(0.5 * dg.Norm(0, in k), 0.5 * dg.Norm(1, in k), 0.5 * dg.Norm(2, in k), 0.5 * dg.Norm(3, in k));
}
