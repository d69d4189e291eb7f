using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Tensors;

/// <summary>First partials of a symmetric tensor: ∂_α g_μν, 4 × 10 components (block α, packed (μ, ν)).</summary>
public struct MetricDerivative4
{
    public Packed40 C;

    /// <summary>∂_α g_μν.</summary>
    public double this[int alpha, int mu, int nu]
    {
        readonly get => C[alpha * 10 + SymmetricIndex.Of(mu, nu)];
        set => C[alpha * 10 + SymmetricIndex.Of(mu, nu)] = value;
    }

    /// <summary>Packed slot access: ∂_α of packed component <paramref name="packed"/>.</summary>
    public double this[int alpha, int packed]
    {
        readonly get => C[alpha * 10 + packed];
        set => C[alpha * 10 + packed] = value;
    }

    /// <summary>(∂_α g)(u, u) = ∂_α g_μν u^μ u^ν.</summary>
    public readonly double Norm(int alpha, in Vector4d u)
    {
        int o = alpha * 10;
        ref readonly Packed40 c = ref C;
        return c[o] * u[0] * u[0] + c[o + 4] * u[1] * u[1] + c[o + 7] * u[2] * u[2] + c[o + 9] * u[3] * u[3]
            + 2 * (c[o + 1] * u[0] * u[1] + c[o + 2] * u[0] * u[2] + c[o + 3] * u[0] * u[3]
                + c[o + 5] * u[1] * u[2] + c[o + 6] * u[1] * u[3] + c[o + 8] * u[2] * u[3]);
    }
}
