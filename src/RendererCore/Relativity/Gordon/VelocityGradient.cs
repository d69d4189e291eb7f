using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>The Jacobian of a velocity field, ∂v_i/∂x_j, stored as the three columns ∂v/∂x_j.</summary>
public readonly struct VelocityGradient
{
    /// <summary>∂v/∂x, ∂v/∂y, ∂v/∂z.</summary>
    public readonly Double3 Dx, Dy, Dz;

    public VelocityGradient(Double3 dx, Double3 dy, Double3 dz) { Dx = dx; Dy = dy; Dz = dz; }

    /// <summary>∂v/∂x_j.</summary>
    public Double3 Column(int j) => j == 0 ? Dx : j == 1 ? Dy : Dz;

    /// <summary>The Jacobian of w ↦ a × w (constant a): column j is a × e_j.</summary>
    public static VelocityGradient CrossWith(Double3 a) =>
        new(Double3.Cross(a, Double3.UnitX), Double3.Cross(a, Double3.UnitY), Double3.Cross(a, Double3.UnitZ));

    public static VelocityGradient operator *(VelocityGradient m, double s) => new(m.Dx * s, m.Dy * s, m.Dz * s);
    public static VelocityGradient operator +(VelocityGradient a, VelocityGradient b) => new(a.Dx + b.Dx, a.Dy + b.Dy, a.Dz + b.Dz);

    /// <summary>The outer product a bᵀ (column j is a·b_j).</summary>
    public static VelocityGradient Outer(Double3 a, Double3 b) => new(a * b.X, a * b.Y, a * b.Z);
}
