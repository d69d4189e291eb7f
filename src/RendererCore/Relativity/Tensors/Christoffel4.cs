using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Tensors;

/// <summary>
/// Christoffel symbols of the second kind Γ^μ_αβ (symmetric in αβ): 4 × 10 = 40 unique components,
/// block μ, packed (α, β).
/// </summary>
public struct Christoffel4
{
    public Packed40 C;

    /// <summary>Γ^μ_αβ.</summary>
    public double this[int mu, int alpha, int beta]
    {
        readonly get => C[mu * 10 + SymmetricIndex.Of(alpha, beta)];
        set => C[mu * 10 + SymmetricIndex.Of(alpha, beta)] = value;
    }

    /// <summary>The geodesic acceleration −Γ^μ_αβ k^α k^β.</summary>
    public readonly Vector4d Acceleration(in Vector4d k)
    {
        Vector4d a = default;
        ref readonly Packed40 c = ref C;
        for (int mu = 0; mu < 4; mu++)
        {
            int o = mu * 10;
            a[mu] = -(c[o] * k[0] * k[0] + c[o + 4] * k[1] * k[1] + c[o + 7] * k[2] * k[2] + c[o + 9] * k[3] * k[3]
                + 2 * (c[o + 1] * k[0] * k[1] + c[o + 2] * k[0] * k[2] + c[o + 3] * k[0] * k[3]
                    + c[o + 5] * k[1] * k[2] + c[o + 6] * k[1] * k[3] + c[o + 8] * k[2] * k[3]));
        }
        return a;
    }
}
