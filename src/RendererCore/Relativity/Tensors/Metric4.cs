using System;
using XPrimeRay.RendererCore.Relativity;

namespace XPrimeRay.RendererCore.Relativity.Tensors;

/// <summary>
/// A symmetric 4×4 tensor (g_μν or g^μν), ten unique components packed by <see cref="SymmetricIndex"/>.
/// </summary>
public struct Metric4
{
    /// <summary>Packed components; slot <see cref="SymmetricIndex.Of"/>(μ, ν).</summary>
    public Packed10 C;

    public double this[int mu, int nu]
    {
        readonly get => C[SymmetricIndex.Of(mu, nu)];
        set => C[SymmetricIndex.Of(mu, nu)] = value;
    }

    /// <summary>Minkowski η = diag(−1, 1, 1, 1) (also its own inverse).</summary>
    public static Metric4 Minkowski()
    {
        Metric4 g = default;
        g.C[0] = -1; g.C[4] = 1; g.C[7] = 1; g.C[9] = 1;
        return g;
    }

    /// <summary>Diagonal tensor diag(d0, d1, d2, d3).</summary>
    public static Metric4 Diagonal(double d0, double d1, double d2, double d3)
    {
        Metric4 g = default;
        g.C[0] = d0; g.C[4] = d1; g.C[7] = d2; g.C[9] = d3;
        return g;
    }

    /// <summary>g(u, v) = g_μν u^μ v^ν.</summary>
    public readonly double Dot(in Vector4d u, in Vector4d v)
    {
        double s = 0;
        for (int mu = 0; mu < 4; mu++)
        {
            double row = 0;
            for (int nu = 0; nu < 4; nu++) row += this[mu, nu] * v[nu];
            s += u[mu] * row;
        }
        return s;
    }

    /// <summary>g(u, u), using the symmetry (ten products).</summary>
    public readonly double Norm(in Vector4d u)
    {
        ref readonly Packed10 c = ref C;
        return c[0] * u[0] * u[0] + c[4] * u[1] * u[1] + c[7] * u[2] * u[2] + c[9] * u[3] * u[3]
            + 2 * (c[1] * u[0] * u[1] + c[2] * u[0] * u[2] + c[3] * u[0] * u[3]
                + c[5] * u[1] * u[2] + c[6] * u[1] * u[3] + c[8] * u[2] * u[3]);
    }

    /// <summary>Index lowering (or raising, for g^μν): (g·u)_μ = g_μν u^ν.</summary>
    public readonly Vector4d Apply(in Vector4d u)
    {
        ref readonly Packed10 c = ref C;
        return new Vector4d(
            c[0] * u[0] + c[1] * u[1] + c[2] * u[2] + c[3] * u[3],
            c[1] * u[0] + c[4] * u[1] + c[5] * u[2] + c[6] * u[3],
            c[2] * u[0] + c[5] * u[1] + c[7] * u[2] + c[8] * u[3],
            c[3] * u[0] + c[6] * u[1] + c[8] * u[2] + c[9] * u[3]);
    }

    /// <summary>
    /// Inverse by the adjugate (cofactor) formula on the full matrix; exact for any non-singular symmetric
    /// tensor. Returns false (and a NaN-free zero tensor) when the determinant vanishes or is not finite.
    /// </summary>
    public readonly bool TryInverse(out Metric4 inverse)
    {
        double a00 = this[0, 0], a01 = this[0, 1], a02 = this[0, 2], a03 = this[0, 3];
        double a11 = this[1, 1], a12 = this[1, 2], a13 = this[1, 3];
        double a22 = this[2, 2], a23 = this[2, 3], a33 = this[3, 3];
        // 2×2 minors of rows (2,3) and rows (0,1), Laplace expansion along row pairs.
        double s0 = a00 * a11 - a01 * a01, s1 = a00 * a12 - a02 * a01, s2 = a00 * a13 - a03 * a01;
        double s3 = a01 * a12 - a02 * a11, s4 = a01 * a13 - a03 * a11, s5 = a02 * a13 - a03 * a12;
        double c5 = a22 * a33 - a23 * a23, c4 = a12 * a33 - a13 * a23, c3 = a12 * a23 - a13 * a22;
        double c2 = a02 * a33 - a03 * a23, c1 = a02 * a23 - a03 * a22, c0 = a02 * a13 - a03 * a12;
        double det = s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * c0;
        inverse = default;
        if (det == 0 || !double.IsFinite(det)) return false;
        double id = 1.0 / det;
        inverse[0, 0] = (a11 * c5 - a12 * c4 + a13 * c3) * id;
        inverse[0, 1] = (-a01 * c5 + a02 * c4 - a03 * c3) * id;
        inverse[0, 2] = (a13 * s5 - a23 * s4 + a33 * s3) * id;
        inverse[0, 3] = (-a12 * s5 + a22 * s4 - a23 * s3) * id;
        inverse[1, 1] = (a00 * c5 - a02 * c2 + a03 * c1) * id;
        inverse[1, 2] = (-a03 * s5 + a23 * s2 - a33 * s1) * id;
        inverse[1, 3] = (a02 * s5 - a22 * s2 + a23 * s1) * id;
        inverse[2, 2] = (a03 * s4 - a13 * s2 + a33 * s0) * id;
        inverse[2, 3] = (-a02 * s4 + a12 * s2 - a23 * s0) * id;
        inverse[3, 3] = (a02 * s3 - a12 * s1 + a22 * s0) * id;
        return true;
    }

    /// <summary>The inverse; throws when singular (set-up paths only; hot paths use <see cref="TryInverse"/>).</summary>
    public readonly Metric4 Inverse() =>
        TryInverse(out Metric4 inv) ? inv : throw new InvalidOperationException("metric is singular");
}
