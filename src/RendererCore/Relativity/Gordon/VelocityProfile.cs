using System;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Relativity.Gordon;

/// <summary>
/// One compiled velocity profile (see <see cref="MediumVelocityKind"/>): v(x) and its exact Jacobian in world
/// coordinates. A switch on the kind, no dispatch; Expression profiles call their compiled formulas.
/// </summary>
public readonly struct VelocityProfile
{
    private static readonly string[] Xyz = ["x", "y", "z"];

    public readonly MediumVelocityKind Kind;
    private readonly Double3 _vector; // uniform v, or Ω
    private readonly Double3 _center, _axis;
    private readonly double _kappa, _core2; // Γ/2π, r_c²
    private readonly CompiledFunction? _vx, _vy, _vz;

    private VelocityProfile(MediumVelocityKind kind, Double3 vector, Double3 center, Double3 axis, double kappa, double core2,
        CompiledFunction? vx = null, CompiledFunction? vy = null, CompiledFunction? vz = null)
    {
        Kind = kind; _vector = vector; _center = center; _axis = axis; _kappa = kappa; _core2 = core2;
        _vx = vx; _vy = vy; _vz = vz;
    }

    public static VelocityProfile Uniform(Double3 v) => new(MediumVelocityKind.Uniform, v, default, default, 0, 0);

    public static VelocityProfile RigidRotation(Double3 omega, Double3 center) =>
        new(MediumVelocityKind.RigidRotation, omega, center, default, 0, 0);

    /// <summary>Vortex of circulation Γ about the axis through <paramref name="center"/>.</summary>
    /// <exception cref="ArgumentException">Zero axis or core radius ≤ 0.</exception>
    public static VelocityProfile Vortex(double circulation, double coreRadius, Double3 axis, Double3 center)
    {
        if (!(coreRadius > 0)) throw new ArgumentException($"vortex core radius must be > 0, got {coreRadius}");
        if (!(axis.Length() > 0)) throw new ArgumentException("vortex axis must be non-zero");
        return new(MediumVelocityKind.Vortex, default, center, axis.Normalized(), circulation / (2 * Math.PI), coreRadius * coreRadius);
    }

    /// <summary>Three formulas over world x, y, z.</summary>
    /// <exception cref="ExpressionException">A formula does not parse.</exception>
    /// <exception cref="ArgumentException">Not exactly three formulas.</exception>
    public static VelocityProfile Expression(System.Collections.Generic.IReadOnlyList<string> components)
    {
        if (components.Count != 3) throw new ArgumentException($"an Expression velocity needs 3 components (v_x, v_y, v_z), got {components.Count}");
        return new(MediumVelocityKind.Expression, default, default, default, 0, 0,
            ExpressionCompiler.Compile(components[0], Xyz), ExpressionCompiler.Compile(components[1], Xyz),
            ExpressionCompiler.Compile(components[2], Xyz));
    }

    /// <summary>Compiles a description; <paramref name="fieldOrigin"/> is the default centre.</summary>
    public static VelocityProfile From(MediumVelocityDesc d, Double3 fieldOrigin) => d.Kind switch
    {
        MediumVelocityKind.Uniform => Uniform(d.Velocity),
        MediumVelocityKind.RigidRotation => RigidRotation(d.AngularVelocity, d.Center ?? fieldOrigin),
        MediumVelocityKind.Vortex => Vortex(d.Circulation, d.CoreRadius, d.Axis, d.Center ?? fieldOrigin),
        MediumVelocityKind.Expression => Expression(d.Components ?? throw new ArgumentException("an Expression velocity needs components")),
        _ => throw new ArgumentOutOfRangeException(nameof(d), d.Kind, "unknown velocity kind"),
    };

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
            {
                Span<double> x = stackalloc double[3];
                x[0] = p.X; x[1] = p.Y; x[2] = p.Z;
                Span<double> gx = stackalloc double[3], gy = stackalloc double[3], gz = stackalloc double[3];
                double vx = _vx!.Evaluate(x, gx), vy = _vy!.Evaluate(x, gy), vz = _vz!.Evaluate(x, gz);
                jacobian = new VelocityGradient(new Double3(gx[0], gy[0], gz[0]), new Double3(gx[1], gy[1], gz[1]),
                    new Double3(gx[2], gy[2], gz[2]));
                return new Double3(vx, vy, vz);
            }
        }
    }

    /// <summary>
    /// An upper bound of |v| over the box when one is exact and cheap (uniform: |v|; rotation: the largest
    /// corner value, as |Ω × r| is convex; vortex: Γ/(4π r_c), its global maximum); NaN for expressions.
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
