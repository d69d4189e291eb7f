using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// The closed-form velocity laws (uniform flow, rigid rotation, line vortex) and their exact Jacobians, as one blittable
/// struct: <see cref="VelocityProfile"/> evaluates its analytic kinds here on the CPU and GPU kernels read the same struct
/// from device buffers, so the laws exist once. Free of classes, spans and throws. An Expression kind answers v = 0.
/// </summary>
public readonly struct AnalyticVelocity
{
    public readonly MediumVelocityKind Kind;
    private readonly Double3 _vector; // uniform v, or Ω
    private readonly Double3 _center, _axis;
    private readonly double _kappa, _core2; // Γ/2π, r_c²

    internal AnalyticVelocity(MediumVelocityKind kind, Double3 vector, Double3 center, Double3 axis, double kappa, double core2)
    {
        Kind = kind; _vector = vector; _center = center; _axis = axis; _kappa = kappa; _core2 = core2;
    }

    /// <summary>v at world point <paramref name="p"/>; <paramref name="jacobian"/> receives ∂v_i/∂x_j.</summary>
    public Double3 At(Double3 p, out VelocityGradient jacobian)
    {
        switch (Kind)
        {
            case MediumVelocityKind.Uniform:
                jacobian = default;
                return _vector;
            case MediumVelocityKind.RigidRotation:
                jacobian = VelocityGradient.CrossWith(_vector);
                return Double3.Cross(_vector, p - _center);
            case MediumVelocityKind.Vortex:
            {
                // â × r = â × r⊥, so w = â × r has the constant Jacobian [â]×; s² = |r⊥|² has gradient 2 r⊥.
                Double3 r = p - _center;
                Double3 perp = r - _axis * Double3.Dot(_axis, r);
                var w = Double3.Cross(_axis, r);
                double inv = 1 / (perp.LengthSquared() + _core2);
                jacobian = VelocityGradient.CrossWith(_axis) * (_kappa * inv)
                    + VelocityGradient.Outer(w, perp) * (-2 * _kappa * inv * inv);
                return w * (_kappa * inv);
            }
            default:
                jacobian = default;
                return default;
        }
    }

    /// <summary>
    /// An upper bound of |v| over the box (uniform: |v|; rotation: the largest corner value, as |Ω × r| is convex;
    /// vortex: Γ/(4π r_c), its global maximum); NaN for expressions.
    /// </summary>
    public double SpeedBound(in Aabb3 box)
    {
        switch (Kind)
        {
            case MediumVelocityKind.Uniform: return _vector.Length();
            case MediumVelocityKind.Vortex: return Math.Abs(_kappa) / (2 * Math.Sqrt(_core2));
            case MediumVelocityKind.RigidRotation:
                double m = 0;
                for (int c = 0; c < 8; c++)
                {
                    var corner = new Double3((c & 1) != 0 ? box.Max.X : box.Min.X, (c & 2) != 0 ? box.Max.Y : box.Min.Y,
                        (c & 4) != 0 ? box.Max.Z : box.Min.Z);
                    m = Math.Max(m, Double3.Cross(_vector, corner - _center).Length());
                }
                return m;
            default: return double.NaN;
        }
    }
}
