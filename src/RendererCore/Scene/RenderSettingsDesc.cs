using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>How rays are advanced in Tier 0.</summary>
public enum TransportMode : byte
{
    /// <summary>Integrate the ray equation through the fields' refractive index.</summary>
    IntegratedField = 0,
    /// <summary>Charter §8.2 analytic-bend preview: parametric deflection β·t^γ·bendScale, no field evaluation.</summary>
    AnalyticBend = 1,
}

/// <summary>Which law carries light through the scene's fields (charter §7.3, §13.1).</summary>
public enum TransportModel : byte
{
    /// <summary>Tier 0: the GRIN ray equation in the fields' refractive index.</summary>
    Grin = 0,
    /// <summary>
    /// Upward bridge: null geodesics of the fields' Gordon optical metric (moving media drag light), through
    /// the Tier-2 geodesic transport with DOPRI5.
    /// </summary>
    GordonGeodesic = 1,
}

/// <summary>Tier-0 render settings (charter §8.2–§8.3).</summary>
public sealed record RenderSettingsDesc
{
    public TransportMode Transport { get; init; } = TransportMode.IntegratedField;
    /// <summary>GRIN ray equation or Gordon-metric geodesics for <see cref="TransportMode.IntegratedField"/>.</summary>
    public TransportModel TransportModel { get; init; } = TransportModel.Grin;
    public IntegratorKind Integrator { get; init; } = IntegratorKind.RK4;
    /// <summary>Absolute and relative local-error tolerance of the adaptive integrators.</summary>
    public double Tolerance { get; init; } = 1e-6;
    /// <summary>Nominal step length (world units of arc length) for fixed-step integrators.</summary>
    public double StepLength { get; init; } = 0.05;
    public double MinStepLength { get; init; } = 1e-4;
    public double MaxStepLength { get; init; } = 0.5;
    /// <summary>Shrinks steps where the ray bends: h = StepLength / (1 + gain·κ·StepLength).</summary>
    public double StepAdaptGain { get; init; } = 4;
    /// <summary>Factor by which steps grow where the field is negligible (outside all fields: up to MaxStepLength).</summary>
    public double LowCurvatureBoost { get; init; } = 4;
    /// <summary>A RaySeg is emitted every this many integration steps.</summary>
    public int CollisionEveryNSteps { get; init; } = 4;
    public int MaxSteps { get; init; } = 4000;
    /// <summary>
    /// Surfaces a path may meet at mirrors and dielectrics, the camera ray's hit included; a branch that would go
    /// deeper adds no light and counts as <see cref="Transport.TerminationCode.PathDepth"/>.
    /// </summary>
    public int MaxPathDepth { get; init; } = 8;
    /// <summary>Largest <see cref="MaxPathDepth"/>: spawned rays recurse once per surface, and this keeps the stack small.</summary>
    public const int MaxPathDepthLimit = 64;
    /// <summary>Trace a shadow ray towards the light from every diffuse hit (Tier-0 GRIN scenes; docs/GEOMETRY.md "Shadows").</summary>
    public bool Shadows { get; init; } = true;
    /// <summary>
    /// Ray footprints (docs/GEOMETRY.md "Ray footprints"): each camera ray's sky and first-surface lookups are filtered
    /// over what its pixel covers there, and point stars are splatted with their lensing magnification. Null: the
    /// backend's default (on in the CPU backends; the gpu backend renders centre-ray lookups and refuses true).
    /// </summary>
    public bool? Footprints { get; init; }
    /// <summary>Rays farther than this from the origin, leaving, with no field ahead, escape.</summary>
    public double EscapeRadius { get; init; } = 200;
    public ulong Seed { get; init; }
    public double Exposure { get; init; } = 1;
    /// <summary>Analytic bend: deflection angle β·t^γ·bendScale at travelled distance t.</summary>
    public double BendBeta { get; init; } = 0.05;
    public double BendGamma { get; init; } = 1;
    public double BendScale { get; init; } = 1;
    /// <summary>Use the cached CachedFieldGrid of n and ∇n instead of analytic evaluation.</summary>
    public bool UseFieldGrid { get; init; }
    /// <summary>Rescale the optical momentum onto |p| = n after every step (Research Mode Tier 2).</summary>
    public bool ConstraintProjection { get; init; }
    public int FieldGridResolution { get; init; } = 64;
    /// <summary>
    /// Curved-hit refinement tolerance τ relative to the scene's size: τ = this × SceneSnapshot.SceneScale
    /// (docs/GEOMETRY.md). 0 turns refinement off (chord tests only).
    /// </summary>
    public double RefineRelativeTolerance { get; init; } = 1e-6;
    /// <summary>SoftGate: segments refined per pixel per frame at most; beyond it the chord result is used and counted.</summary>
    public int RefinePixelBudget { get; init; } = 64;
    /// <summary>SoftGate: segments refined per frame, as an average per pixel (split evenly over rows, so deterministic).</summary>
    public int RefineFrameBudgetPerPixel { get; init; } = 16;
}
