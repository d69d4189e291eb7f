using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>Velocity profiles a moving medium can have (docs/GORDON.md).</summary>
public enum MediumVelocityKind : byte
{
    /// <summary>v = <see cref="MediumVelocityDesc.Velocity"/> everywhere in the field.</summary>
    Uniform = 0,
    /// <summary>Rigid rotation v = Ω × (x − c).</summary>
    RigidRotation = 1,
    /// <summary>
    /// Line vortex about the axis â through c with a smooth core: v = Γ/(2π) · â × r⊥ / (|r⊥|² + r_c²)
    /// (tends to Γ/(2π r) outside the core, solid-body-like inside, speed at most Γ/(4π r_c)).
    /// </summary>
    Vortex = 2,
    /// <summary>Three formulas for v_x, v_y, v_z over world x, y, z (exact symbolic gradients).</summary>
    Expression = 3,
}

/// <summary>
/// The velocity (units of c) of the medium a field describes, in world coordinates; it applies inside the
/// field's support (its sphere or box of radius ROuter). Media without one are at rest.
/// </summary>
public sealed record MediumVelocityDesc
{
    public MediumVelocityKind Kind { get; init; } = MediumVelocityKind.Uniform;
    /// <summary>Uniform velocity v (|v| &lt; 1).</summary>
    public Double3 Velocity { get; init; }
    /// <summary>Rigid rotation: angular velocity vector Ω.</summary>
    public Double3 AngularVelocity { get; init; }
    /// <summary>Centre of rotation or point on the vortex axis; null means the field's world origin.</summary>
    public Double3? Center { get; init; }
    /// <summary>Vortex axis direction (normalised on use).</summary>
    public Double3 Axis { get; init; } = Double3.UnitZ;
    /// <summary>Vortex circulation Γ.</summary>
    public double Circulation { get; init; }
    /// <summary>Vortex core radius r_c (&gt; 0).</summary>
    public double CoreRadius { get; init; } = 1;
    /// <summary>Expression: formulas for v_x, v_y, v_z over world x, y, z.</summary>
    public IReadOnlyList<string>? Components { get; init; }
}
