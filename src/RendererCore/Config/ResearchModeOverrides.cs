using System.Collections.Generic;

namespace XPrimeRay.RendererCore.Config;

/// <summary>Film group: what is rendered.</summary>
public sealed record FilmOverrides
{
    public int? Width { get; init; }
    public int? Height { get; init; }
    public int? SamplesPerPixel { get; init; }
    public ulong? Seed { get; init; }
    public double? Exposure { get; init; }
    /// <summary>The camera model (<c>--camera</c>, <c>film.camera</c>), replacing the scene's <c>camera.model</c>.</summary>
    public Scene.CameraModelKind? CameraModel { get; init; }
    /// <summary>The reconstruction filter, replacing the scene's <c>camera.filter</c>.</summary>
    public Sampling.PixelFilter? Filter { get; init; }
    /// <summary>Adaptive sampling, replacing the scene's <c>camera.adaptive</c> (<see cref="XPrimeRay.RendererCore.Sampling.AdaptiveSampling.Off"/> turns it off).</summary>
    public Sampling.AdaptiveSampling? Adaptive { get; init; }
    /// <summary>Ray footprints (<c>film.footprints</c>), replacing the scene's <c>render.footprints</c>.</summary>
    public bool? Footprints { get; init; }
}

/// <summary>Broadphase group: how segments find geometry candidates.</summary>
public sealed record BroadphaseOverrides
{
    /// <summary>Segments per ray kept for Pass-2.</summary>
    public int? MaxSegmentsPerRay { get; init; }
}

/// <summary>RayMarch group: how rays are integrated.</summary>
public sealed record RayMarchOverrides
{
    public Integrators.IntegratorKind? Integrator { get; init; }
    public double? Tolerance { get; init; }
    public double? StepLength { get; init; }
    /// <summary>DtMin: the smallest step (world units of arc length).</summary>
    public double? DtMin { get; init; }
    /// <summary>DtMax: the largest step.</summary>
    public double? DtMax { get; init; }
    public int? MaxStepsPerRay { get; init; }
    public int? CollisionEveryNSteps { get; init; }
    public double? EscapeRadius { get; init; }
    /// <summary>Integrate through the fields, or the analytic-bend preview.</summary>
    public Scene.TransportMode? Transport { get; init; }
    /// <summary>GRIN ray equation, or null geodesics of the fields' Gordon optical metric (the upward bridge).</summary>
    public Scene.TransportModel? TransportModel { get; init; }
    /// <summary>Sample n and ∇n on the cached CachedFieldGrid instead of evaluating the fields.</summary>
    public bool? FieldGrid { get; init; }
    /// <summary>Samples per axis of the field grid.</summary>
    public int? FieldGridResolution { get; init; }
    /// <summary>Project the optical momentum back onto |p| = n after every step (the GRIN null constraint).</summary>
    public bool? ConstraintProjection { get; init; }
}

/// <summary>
/// SoftGate group (charter §3.3, §9.2): the budgeted curved-hit refinement of uncertain segments
/// (docs/GEOMETRY.md). MaxProbesPerPixel is the per-pixel refinement budget; disabled means chord tests only.
/// The refinement is deterministic: the charter's random probing (RandomProbeChance) is not offered, so no setting
/// can be accepted and then ignored.
/// </summary>
public sealed record SoftGateOverrides
{
    public bool? Enabled { get; init; }
    public int? MaxProbesPerPixel { get; init; }
}

/// <summary>Budget group: how much work a frame or step may do.</summary>
public sealed record BudgetOverrides
{
    public int? RowsPerBand { get; init; }
    public double? TimeBudgetSeconds { get; init; }
}

/// <summary>Debug group: checks and recordings.</summary>
public sealed record DebugOverrides
{
    /// <summary>Run the film invariant checks (no NaN, segment bound) and fail on violation.</summary>
    public bool? StrictInvariants { get; init; }
}

/// <summary>
/// Metric group: a metric scene's spacetime, geodesic, observer and disk settings as KEY=VALUE in the scene file's
/// spelling (<c>--set metric.tolerance=1e-10</c>, <c>metric.observer.kind=zamo</c>, <c>metric.disk.innerRadius=4</c>),
/// checked by the same declarations as the scene file (<see cref="Scene.MetricParameters.MetricSettings"/>).
/// </summary>
public sealed record MetricSettingOverrides
{
    public IReadOnlyList<KeyValuePair<string, string>> Settings { get; init; } = [];
}

/// <summary>Atlas group: how a scene of several universes renders its wormholes (<c>--set atlas.compositing=film</c>, <c>atlas.passage=tabled</c>).</summary>
public sealed record AtlasOverrides
{
    /// <summary>Per-ray continuation through the throats, or the far mouths' films (a preview).</summary>
    public Scene.AtlasCompositing? Compositing { get; init; }
    /// <summary>Integrated or tabled ball passages.</summary>
    public Scene.AtlasPassage? Passage { get; init; }
}

/// <summary>
/// Shading group: how surfaces are lit (<c>--set shading.KEY=VALUE</c>). Shadows and the path depth apply where rays
/// start at surfaces (Tier-0 GRIN scenes); the light keys wherever the scene has surfaces to light.
/// </summary>
public sealed record ShadingOverrides
{
    /// <summary>Trace shadow rays (the scene's <c>render.shadows</c>).</summary>
    public bool? Shadows { get; init; }
    /// <summary>Surfaces a path may meet at mirrors and dielectrics (the scene's <c>render.maxPathDepth</c>).</summary>
    public int? MaxPathDepth { get; init; }
    /// <summary>The directional light's intensity (the scene's <c>light.intensity</c>).</summary>
    public double? LightIntensity { get; init; }
    /// <summary>The ambient term (the scene's <c>light.ambient</c>).</summary>
    public double? Ambient { get; init; }
    /// <summary>Multiplies every point light's intensity.</summary>
    public double? PointLightScale { get; init; }
}

/// <summary>Typed Research Mode overrides, one record per charter group (§14.2), plus the metric scenes' own group.</summary>
public sealed record ResearchModeOverrides
{
    public FilmOverrides Film { get; init; } = new();
    public BroadphaseOverrides Broadphase { get; init; } = new();
    public RayMarchOverrides RayMarch { get; init; } = new();
    public SoftGateOverrides SoftGate { get; init; } = new();
    public BudgetOverrides Budget { get; init; } = new();
    public DebugOverrides Debug { get; init; } = new();
    public MetricSettingOverrides Metric { get; init; } = new();
    public AtlasOverrides Atlas { get; init; } = new();
    public ShadingOverrides Shading { get; init; } = new();
}
