using System;

namespace XPrimeRay.RendererCore.Fields;

/// <summary>Transport model of a field (charter §7.1).</summary>
public enum MetricModel : byte
{
    /// <summary>Gradient-index medium: the field adds δn to the refractive index.</summary>
    GRIN = 0,
    /// <summary>Charter's present meaning: the GRIN contribution with its gradient negated (δn → −δn).</summary>
    GordonMetric = 1,
}

/// <summary>Support and profile coordinate of a field.</summary>
public enum FieldShapeType : byte
{
    /// <summary>Profile over the local radius ρ = |q|; support is the ball ρ ≤ rOuter.</summary>
    SphereRadial = 0,
    /// <summary>
    /// Support is the local box |q|∞ ≤ rOuter (a real box; non-cubic through the transform's scale).
    /// Profile over the box radius ρ = |q|∞, or over local y with <see cref="FieldFlags.SlabY"/>.
    /// </summary>
    BoxVolume = 1,
}

/// <summary>Profile law δn = amplitude · f(u) over the normalised coordinate u ∈ [0, 1].</summary>
public enum FieldCurveType : byte
{
    /// <summary>f = a + b·u.</summary>
    Linear = 0,
    /// <summary>f = a·(1 − u)^b + c.</summary>
    Power = 1,
    /// <summary>f = a + b·u + c·u².</summary>
    Polynomial = 2,
    /// <summary>f = a·exp(−b·u) + c.</summary>
    Exponential = 3,
    /// <summary>Absolute n given by a user formula over local x, y, z, r.</summary>
    Expression = 4,
    /// <summary>Luneburg lens: n = √(2 − (ρ/R)²) for ρ ≤ R.</summary>
    Luneburg = 5,
    /// <summary>Maxwell fish-eye: n = n₀ / (1 + (ρ/R)²), n₀ = amplitude.</summary>
    MaxwellFishEye = 6,
    /// <summary>Eaton lens: n = √(2R/ρ − 1) for ρ ≤ R (singular at the centre; clamped to ρ ≥ 1e-3 R).</summary>
    Eaton = 7,
}

/// <summary>Per-field switches.</summary>
[Flags]
public enum FieldFlags : int
{
    None = 0,
    /// <summary>The field is loaded but contributes nothing.</summary>
    Disabled = 1,
    /// <summary>BoxVolume only: profile over local y, u = (q_y + rOuter) / (2·rOuter) — a gradient slab.</summary>
    SlabY = 2,
}
