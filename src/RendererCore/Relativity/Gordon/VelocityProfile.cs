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

    private readonly AnalyticVelocity _laws;
    private readonly CompiledFunction? _vx, _vy, _vz;

    private VelocityProfile(MediumVelocityKind kind, Double3 vector, Double3 center, Double3 axis, double kappa, double core2,
        CompiledFunction? vx = null, CompiledFunction? vy = null, CompiledFunction? vz = null)
    {
        _laws = new AnalyticVelocity(kind, vector, center, axis, kappa, core2);
        _vx = vx; _vy = vy; _vz = vz;
    }

    public MediumVelocityKind Kind => _laws.Kind;

    /// <summary>The closed-form law (what GPU kernels evaluate); an Expression profile's answers v = 0.</summary>
    public AnalyticVelocity Analytic => _laws;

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
        if (_laws.Kind != MediumVelocityKind.Expression) return _laws.At(p, out jacobian);
        Span<double> x = stackalloc double[3];
        x[0] = p.X; x[1] = p.Y; x[2] = p.Z;
        Span<double> gx = stackalloc double[3], gy = stackalloc double[3], gz = stackalloc double[3];
        double vx = _vx!.Evaluate(x, gx), vy = _vy!.Evaluate(x, gy), vz = _vz!.Evaluate(x, gz);
        jacobian = new VelocityGradient(new Double3(gx[0], gy[0], gz[0]), new Double3(gx[1], gy[1], gz[1]),
            new Double3(gx[2], gy[2], gz[2]));
        return new Double3(vx, vy, vz);
    }

    /// <inheritdoc cref="AnalyticVelocity.SpeedBound"/>
    public double SpeedBound(in Aabb3 box) => _laws.SpeedBound(in box);
}
