using System;
using System.Collections.Generic;
using System.Globalization;
using System.Linq;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.RendererCore.Config;

/// <summary>
/// ResolveEffectiveConfig (charter §14.2). Precedence, lowest first: built-in defaults → scene file →
/// preset → Research Mode overrides → CLI flags. Each later layer replaces only the values it sets. The
/// tier is then checked against the result and refuses settings that would break its promise.
/// </summary>
public static class ConfigResolver
{
    public const int DefaultRowsPerBand = 8;
    public const int DefaultMaxSegmentsPerRay = 1 << 16;
    /// <summary>Tier-1 caps: steps per ray and the loosest tolerance that still counts as error-bounded.</summary>
    public const int Tier1MaxStepsCap = 1_000_000;
    public const double Tier1LoosestTolerance = 1e-4;

    /// <summary>
    /// The tightest tolerance double precision supports: its unit roundoff is 1.1e-16, and an embedded error estimate
    /// (RKF45, DOPRI5) is the difference of two solutions each rounded at that level, so below about 100 ulps it measures
    /// rounding, not truncation; the controller then shrinks every step to its minimum and the ray runs out of steps.
    /// </summary>
    public const double SmallestTolerance = 1e-14;

    /// <summary>The effective configuration of <paramref name="scene"/>: its settings merged with every layer, checked and hashed.</summary>
    /// <param name="scene">The authored scene (its render settings are the base layer).</param>
    /// <param name="sceneContentHash">Hash of the scene's content, part of the configuration hash.</param>
    /// <param name="research">Research Mode: its preset and deterministic mode.</param>
    /// <param name="overrides">The <c>--set GROUP.KEY=VALUE</c> layer, above the quality layer.</param>
    /// <param name="cliFlags">Dedicated CLI flags (<c>--spp</c>, <c>--seed</c> …), the top layer.</param>
    /// <param name="quality">A quality preset's layer (<c>--quality</c>), between the Research Mode preset and <paramref name="overrides"/>.</param>
    public static EffectiveConfig Resolve(SceneDescription scene, string sceneContentHash, ResearchModeConfig research,
        ResearchModeOverrides? overrides = null, ResearchModeOverrides? cliFlags = null, ResearchModeOverrides? quality = null)
    {
        var layers = new List<ResearchModeOverrides>();
        IntegratorTier tier = IntegratorTier.Tier0_Preview;
        bool deterministic = research.DeterministicMode;
        if (research.Enabled)
        {
            (ResearchModeOverrides preset, IntegratorTier presetTier, bool presetDeterministic) = Preset(research.Preset, scene.Render);
            layers.Add(preset);
            tier = research.Tier ?? presetTier;
            deterministic |= presetDeterministic;
        }
        if (quality is not null) layers.Add(quality);
        if (overrides is not null) layers.Add(overrides);
        if (cliFlags is not null) layers.Add(cliFlags);

        CameraDesc cam = scene.Camera;
        RenderSettingsDesc r = scene.Render;
        MetricDesc? metric = scene.Metric;
        if (metric is not null && research.Enabled) metric = MetricLayer.Apply(metric, MetricLayer.Preset(research.Preset, metric));
        for (int i = research.Enabled ? 1 : 0; i < layers.Count; i++)
        {
            // Only what the user set is checked for applicability: the presets set what applies to the scene.
            CheckApplies(scene, layers[i]);
            if (metric is not null) metric = MetricLayer.Apply(metric, layers[i].Metric.Settings);
        }
        AtlasDesc? atlas = scene.Atlas;
        LightDesc light = scene.Light;
        int rowsPerBand = DefaultRowsPerBand, maxSegments = DefaultMaxSegmentsPerRay;
        double? timeBudget = null;
        bool projection = false, strict = false, softGate = r.RefinePixelBudget > 0;
        int maxProbes = r.RefinePixelBudget;
        foreach (var o in layers)
        {
            cam = cam with
            {
                Width = o.Film.Width ?? cam.Width, Height = o.Film.Height ?? cam.Height,
                SamplesPerPixel = o.Film.SamplesPerPixel ?? cam.SamplesPerPixel,
                Model = o.Film.CameraModel ?? cam.Model,
                Filter = o.Film.Filter ?? cam.Filter, Adaptive = o.Film.Adaptive ?? cam.Adaptive,
            };
            r = r with
            {
                Seed = o.Film.Seed ?? r.Seed, Exposure = o.Film.Exposure ?? r.Exposure, Footprints = o.Film.Footprints ?? r.Footprints,
                Integrator = o.RayMarch.Integrator ?? r.Integrator, Tolerance = o.RayMarch.Tolerance ?? r.Tolerance,
                StepLength = o.RayMarch.StepLength ?? r.StepLength, MinStepLength = o.RayMarch.DtMin ?? r.MinStepLength,
                MaxStepLength = o.RayMarch.DtMax ?? r.MaxStepLength, MaxSteps = o.RayMarch.MaxStepsPerRay ?? r.MaxSteps,
                CollisionEveryNSteps = o.RayMarch.CollisionEveryNSteps ?? r.CollisionEveryNSteps,
                EscapeRadius = o.RayMarch.EscapeRadius ?? r.EscapeRadius,
            };
            r = r with
            {
                Transport = o.RayMarch.Transport ?? r.Transport, TransportModel = o.RayMarch.TransportModel ?? r.TransportModel,
                UseFieldGrid = o.RayMarch.FieldGrid ?? r.UseFieldGrid, FieldGridResolution = o.RayMarch.FieldGridResolution ?? r.FieldGridResolution,
            };
            projection = o.RayMarch.ConstraintProjection ?? projection;
            maxSegments = o.Broadphase.MaxSegmentsPerRay ?? maxSegments;
            softGate = o.SoftGate.Enabled ?? softGate;
            maxProbes = o.SoftGate.MaxProbesPerPixel ?? maxProbes;
            rowsPerBand = o.Budget.RowsPerBand ?? rowsPerBand;
            timeBudget = o.Budget.TimeBudgetSeconds ?? timeBudget;
            strict = o.Debug.StrictInvariants ?? strict;
            if (atlas is not null && o.Atlas.Compositing is { } compositing) atlas = atlas with { Compositing = compositing };
            if (atlas is not null && o.Atlas.Passage is { } passage) atlas = atlas with { Passage = passage };
            r = r with { Shadows = o.Shading.Shadows ?? r.Shadows, MaxPathDepth = o.Shading.MaxPathDepth ?? r.MaxPathDepth };
            light = light with
            {
                Intensity = o.Shading.LightIntensity ?? light.Intensity, Ambient = o.Shading.Ambient ?? light.Ambient,
                Points = o.Shading.PointLightScale is { } k ? [.. light.Points.Select(p => p with { Intensity = p.Intensity * k })] : light.Points,
            };
        }
        // The Gordon bridge always integrates with DOPRI5 (GordonTransportSelector): say so rather than echo the Tier-0 choice.
        if (r.TransportModel == TransportModel.GordonGeodesic && metric is null) r = r with { Integrator = IntegratorKind.DOPRI5 };
        CheckRayMarchApplies(scene, r, layers.Skip(research.Enabled ? 1 : 0).ToArray());
        CheckShadingApplies(scene, r, metric, layers.Skip(research.Enabled ? 1 : 0).ToArray());
        ValidateRanges(cam, r, rowsPerBand, maxSegments, timeBudget);
        CheckCameraModel(cam);
        if (metric is null) CheckTier(tier, r, deterministic, projection, timeBudget);
        else
        {
            CheckTierCommon(tier, deterministic, timeBudget);
            MetricLayer.CheckTier(tier, metric);
        }
        // SoftGate is the budgeted curved-hit refinement (docs/GEOMETRY.md): disabled means chord tests only.
        r = r with { ConstraintProjection = projection, RefinePixelBudget = softGate ? maxProbes : 0 };

        var values = new Dictionary<string, string>(StringComparer.Ordinal)
        {
            ["scene.sha256"] = sceneContentHash,
            ["research.enabled"] = B(research.Enabled),
            ["research.preset"] = research.Enabled ? research.Preset.ToString() : nameof(ResearchPreset.Off),
            ["research.tier"] = tier.ToString(),
            ["research.deterministic"] = B(deterministic),
            ["film.width"] = I(cam.Width), ["film.height"] = I(cam.Height), ["film.spp"] = I(cam.SamplesPerPixel),
            ["film.camera"] = CameraModel.FilmCamera.Name(cam.Model),
            ["film.filter"] = string.Create(CultureInfo.InvariantCulture, $"{cam.Filter.Kind.ToString().ToLowerInvariant()} r={cam.Filter.Radius:G}"),
            ["film.adaptive"] = cam.Adaptive.Enabled
                ? string.Create(CultureInfo.InvariantCulture, $"min {cam.Adaptive.MinSamples}, noise {cam.Adaptive.NoiseTarget:G}") : "off",
            ["film.seed"] = r.Seed.ToString(CultureInfo.InvariantCulture), ["film.exposure"] = D(r.Exposure),
            // Unset, the CPU backends trace footprints and the gpu backend reads each ray's centre: say both.
            ["film.footprints"] = r.Footprints is bool fp ? B(fp) : "default (cpu backends on, gpu off)",
            ["raymarch.transport"] = r.Transport.ToString(), ["raymarch.transportModel"] = r.TransportModel.ToString(),
            ["raymarch.integrator"] = r.Integrator.ToString(),
            ["raymarch.tolerance"] = D(r.Tolerance), ["raymarch.stepLength"] = D(r.StepLength),
            ["raymarch.dtMin"] = D(r.MinStepLength), ["raymarch.dtMax"] = D(r.MaxStepLength),
            ["raymarch.stepAdaptGain"] = D(r.StepAdaptGain), ["raymarch.lowCurvatureBoost"] = D(r.LowCurvatureBoost),
            ["raymarch.maxStepsPerRay"] = I(r.MaxSteps), ["raymarch.collisionEveryNSteps"] = I(r.CollisionEveryNSteps),
            ["raymarch.escapeRadius"] = D(r.EscapeRadius), ["raymarch.constraintProjection"] = B(projection),
            ["raymarch.fieldGrid"] = r.UseFieldGrid ? I(r.FieldGridResolution) : "off",
            ["raymarch.analyticBend"] = $"{D(r.BendBeta)},{D(r.BendGamma)},{D(r.BendScale)}",
            ["broadphase.maxSegmentsPerRay"] = I(maxSegments),
            ["softgate.enabled"] = B(softGate), ["softgate.maxProbesPerPixel"] = I(maxProbes),
            ["softgate.frameBudgetPerPixel"] = I(r.RefineFrameBudgetPerPixel), ["softgate.refineRelativeTolerance"] = D(r.RefineRelativeTolerance),
            ["budget.rowsPerBand"] = I(rowsPerBand), ["budget.timeBudgetSeconds"] = timeBudget is { } t ? D(t) : "none",
            ["debug.strictInvariants"] = B(strict),
        };
        IReadOnlyCollection<string> rayMarch = RayMarchKeys.For(scene, r);
        foreach (string key in values.Keys.Where(k => k.StartsWith("raymarch.", StringComparison.Ordinal) && !rayMarch.Contains(k)).ToArray())
            values.Remove(key);
        // Shadow and spawned rays start at surfaces, which only the Tier-0 GRIN transport does (docs/GEOMETRY.md).
        if (SpawnsAtSurfaces(metric, r))
        {
            values["shading.shadows"] = B(r.Shadows);
            values["shading.maxPathDepth"] = I(r.MaxPathDepth);
        }
        if (HasSurfaces(scene))
        {
            values["shading.lightIntensity"] = D(light.Intensity);
            values["shading.ambient"] = D(light.Ambient);
            if (light.Points.Count > 0) values["shading.pointLights"] = string.Join("; ", light.Points.Select(p => D(p.Intensity)));
        }
        if (metric is not null) MetricLayer.AddValues(values, metric, scene.Fields.Count(f => (f.Flags & Fields.FieldFlags.Disabled) == 0));
        if (atlas is not null)
        {
            values["atlas.compositing"] = atlas.Compositing == AtlasCompositing.Film ? I(atlas.FilmWidth) + "x" + I(atlas.FilmHeight) + " film" : "perRay";
            // Unset, the passage is chosen here from the scene's geometry and the resolved SoftGate, so the banner, stats and hash name what runs.
            (AtlasPassage passage, string why) = Snapshot.AtlasPassageChoice.Choose(scene with { Atlas = atlas, Render = r });
            atlas = atlas with { Passage = passage };
            values["atlas.passage"] = (passage == AtlasPassage.Tabled ? "tabled" : "integrated") + (why == "set" ? "" : $" ({why})");
        }
        return new EffectiveConfig
        {
            Scene = scene with { Camera = cam, Render = r, Metric = metric, Atlas = atlas, Light = light },
            Values = values,
            Tier = tier,
            DeterministicMode = deterministic,
            ConstraintProjection = projection,
            RowsPerBand = rowsPerBand,
            MaxSegmentsPerRay = maxSegments,
            TimeBudgetSeconds = timeBudget,
            StrictInvariants = strict,
        };
    }

    private static (ResearchModeOverrides, IntegratorTier, bool) Preset(ResearchPreset preset, RenderSettingsDesc r)
    {
        bool adaptive = r.Integrator is IntegratorKind.RKF45 or IntegratorKind.DOPRI5;
        return preset switch
        {
            ResearchPreset.Validate => (new ResearchModeOverrides
            {
                RayMarch = new RayMarchOverrides { Integrator = adaptive ? null : IntegratorKind.DOPRI5, Tolerance = Math.Min(r.Tolerance, 1e-8) },
                Debug = new DebugOverrides { StrictInvariants = true },
            }, IntegratorTier.Tier1_ErrorBounded, true),
            ResearchPreset.PaperMatch => (new ResearchModeOverrides
            {
                RayMarch = new RayMarchOverrides { Integrator = IntegratorKind.DOPRI5, Tolerance = Math.Min(r.Tolerance, 1e-10), ConstraintProjection = true },
                Debug = new DebugOverrides { StrictInvariants = true },
            }, IntegratorTier.Tier2_InvariantPreserving, true),
            ResearchPreset.StressTest => (new ResearchModeOverrides
            {
                RayMarch = new RayMarchOverrides { Integrator = adaptive ? null : IntegratorKind.RKF45, MaxStepsPerRay = 200, CollisionEveryNSteps = 1 },
                Debug = new DebugOverrides { StrictInvariants = true },
            }, IntegratorTier.Tier1_ErrorBounded, true),
            _ => (new ResearchModeOverrides(), IntegratorTier.Tier0_Preview, false),
        };
    }

    private static void ValidateRanges(CameraDesc c, RenderSettingsDesc r, int rows, int maxSegments, double? budget)
    {
        if (c.Width is < 1 or > 16384 || c.Height is < 1 or > 16384) throw new ConfigRefusedException($"film size {c.Width}x{c.Height} is outside 1..16384.");
        if (c.SamplesPerPixel < 1) throw new ConfigRefusedException("film.spp must be at least 1.");
        if (!(r.Tolerance > 0)) throw new ConfigRefusedException("raymarch.tolerance must be positive.");
        if (r.Tolerance < SmallestTolerance)
            throw new ConfigRefusedException(string.Create(CultureInfo.InvariantCulture,
                $"raymarch.tolerance {r.Tolerance:g} is below {SmallestTolerance:g}, the smallest error double precision resolves; use a tolerance from {SmallestTolerance:g} up (1e-6 to 1e-10 is typical)."));
        if (!(r.StepLength > 0) || !(r.MinStepLength > 0) || r.MinStepLength > r.MaxStepLength)
            throw new ConfigRefusedException($"steps must satisfy 0 < dtMin ≤ dtMax and stepLength > 0 (got dtMin={r.MinStepLength}, dtMax={r.MaxStepLength}, stepLength={r.StepLength}).");
        if (r.MaxSteps < 1 || r.CollisionEveryNSteps < 1) throw new ConfigRefusedException("maxStepsPerRay and collisionEveryNSteps must be at least 1.");
        if (rows < 1 || maxSegments < 1) throw new ConfigRefusedException("budget.rowsPerBand and broadphase.maxSegmentsPerRay must be at least 1.");
        if (budget is { } b && !(b > 0)) throw new ConfigRefusedException("budget.timeBudgetSeconds must be positive.");
        if (r.FieldGridResolution is < 2 or > 512) throw new ConfigRefusedException($"raymarch.fieldGridResolution must be in 2..512 (got {r.FieldGridResolution}).");
    }

    /// <summary>What every tier above 0 demands of any scene: a complete render, and deterministic scheduling for Tier 2.</summary>
    private static void CheckTierCommon(IntegratorTier tier, bool deterministic, double? budget)
    {
        if (tier == IntegratorTier.Tier0_Preview) return;
        string name = tier.ToString();
        if (budget is not null)
            throw new ConfigRefusedException($"{name} refuses a time budget: a render stopped part-way does not meet the tier's sample count; drop budget.timeBudgetSeconds.");
        if (tier == IntegratorTier.Tier2_InvariantPreserving && !deterministic)
            throw new ConfigRefusedException($"{name} needs DeterministicMode: its scheduling must be deterministic; turn it on.");
    }

    /// <summary>
    /// A user override of a key the scene's transport does not read is refused, naming the key and what does apply:
    /// raymarch keys in a metric scene (or ones an analytic-bend or Gordon-bridge scene ignores), metric keys without a metric.
    /// </summary>
    /// <summary>
    /// A camera whose model was replaced (<c>--camera</c>) must still be buildable, and the scene's lens or window settings
    /// must belong to the model now in use: a setting that no longer applies is refused, not dropped.
    /// </summary>
    private static void CheckCameraModel(CameraDesc c)
    {
        string model = CameraModel.FilmCamera.Name(c.Model);
        if (c.Model != Scene.CameraModelKind.ThinLens && (c.Aperture ?? c.FocusDistance) is not null)
            throw new ConfigRefusedException($"the scene's camera sets {(c.Aperture is not null ? "aperture" : "focusDistance")}, which only the thinLens model uses, "
                + $"but the camera model is {model}; remove it from the scene or use the thinLens model.");
        if (c.Model != Scene.CameraModelKind.Orthographic && c.ViewHeight is not null)
            throw new ConfigRefusedException($"the scene's camera sets viewHeight, which only the orthographic model uses, but the camera model is {model}; "
                + "remove it from the scene or use the orthographic model.");
        if (CameraModel.FilmCamera.Problem(c) is { } problem) throw new ConfigRefusedException(problem + ".");
        if (c.Adaptive.Enabled && c.Adaptive.MinSamples > c.SamplesPerPixel)
            throw new ConfigRefusedException($"adaptive sampling's minSamples ({c.Adaptive.MinSamples}) exceeds film.spp ({c.SamplesPerPixel}), the most a pixel may take; "
                + "raise the sample count or lower camera.adaptive.minSamples.");
    }

    private static void CheckApplies(SceneDescription scene, ResearchModeOverrides o)
    {
        if ((o.Atlas.Compositing ?? (object?)o.Atlas.Passage) is not null && scene.Atlas is null)
            throw new ConfigRefusedException($"{(o.Atlas.Compositing is not null ? "atlas.compositing" : "atlas.passage")} applies only to scenes with an \"atlas\" of universes joined by wormholes; this scene has none.");
        if (scene.Metric is { } m)
        {
            if (RayMarchKeys.SetIn(o.RayMarch).FirstOrDefault() is { } key)
                throw new ConfigRefusedException($"{key} does not apply to this scene: its light follows the {m.Kind} metric's null geodesics, " +
                    $"set by {MetricLayer.KeysOf(m)}.");
            return;
        }
        if (o.Metric.Settings.Count > 0)
            throw new ConfigRefusedException($"{MetricLayer.Prefix}{o.Metric.Settings[0].Key} applies only to scenes with a \"metric\"; this scene's rays are set by raymarch.*.");
    }

    /// <summary>
    /// The raymarch keys the user set must be ones the resolved transport reads (checked once every layer is merged: an
    /// integrator set in one layer decides whether a tolerance set in another applies).
    /// </summary>
    private static void CheckRayMarchApplies(SceneDescription scene, RenderSettingsDesc r, IReadOnlyList<ResearchModeOverrides> userLayers)
    {
        if (scene.Metric is not null) return;
        IReadOnlyCollection<string> applies = RayMarchKeys.For(scene, r);
        bool bend = r.Transport == TransportMode.AnalyticBend, gordon = !bend && r.TransportModel == TransportModel.GordonGeodesic;
        string what = bend ? "the analytic-bend preview" : gordon ? "the Gordon bridge (DOPRI5 null geodesics of the fields' optical metric)"
            : $"the GRIN transport with {r.Integrator}";
        foreach (ResearchModeOverrides o in userLayers)
            foreach (string key in RayMarchKeys.SetIn(o.RayMarch))
            {
                if (key == RayMarchKeys.Tolerance && !bend && !gordon && !applies.Contains(key))
                    throw new ConfigRefusedException($"{key} does not apply to {what}: only the adaptive integrators (RKF45, DOPRI5) have a " +
                        "tolerance; set raymarch.integrator=DOPRI5 as well, or drop it.");
                if (!applies.Contains(key))
                    throw new ConfigRefusedException($"{key} does not apply to {what}; it reads {string.Join(", ", applies)}.");
                if (gordon && key == RayMarchKeys.Integrator && o.RayMarch.Integrator != IntegratorKind.DOPRI5)
                    throw new ConfigRefusedException($"{key}={o.RayMarch.Integrator} does not apply to {what}: it integrates with DOPRI5 only.");
            }
    }

    /// <summary>Shadow and spawned rays start at surfaces, which only the Tier-0 GRIN transport does (docs/GEOMETRY.md).</summary>
    private static bool SpawnsAtSurfaces(MetricDesc? metric, RenderSettingsDesc r) =>
        metric is null && r.Transport == TransportMode.IntegratedField && r.TransportModel == TransportModel.Grin;

    private static bool HasSurfaces(SceneDescription scene) => scene.Primitives.Count + scene.MeshInstances.Count > 0;

    /// <summary>A shading key the user set must be one the scene reads: shadows and path depth where rays start at surfaces, the lights where there are surfaces.</summary>
    private static void CheckShadingApplies(SceneDescription scene, RenderSettingsDesc r, MetricDesc? metric, IReadOnlyList<ResearchModeOverrides> userLayers)
    {
        foreach (ResearchModeOverrides o in userLayers)
        {
            ShadingOverrides s = o.Shading;
            string? spawnKey = s.Shadows is not null ? "shading.shadows" : s.MaxPathDepth is not null ? "shading.maxPathDepth" : null;
            if (spawnKey is not null && !SpawnsAtSurfaces(metric, r))
                throw new ConfigRefusedException($"{spawnKey} does not apply to this scene: shadow and spawned rays start at surfaces, which only the "
                    + "Tier-0 GRIN transport does (this scene's light " + (metric is not null ? $"follows the {metric.Kind} metric" : r.Transport == TransportMode.AnalyticBend
                        ? "takes the analytic bend" : "takes the Gordon bridge") + "); drop it.");
            string? lightKey = s.LightIntensity is not null ? "shading.lightIntensity" : s.Ambient is not null ? "shading.ambient" : s.PointLightScale is not null ? "shading.pointLightScale" : null;
            if (lightKey is not null && !HasSurfaces(scene))
                throw new ConfigRefusedException($"{lightKey} does not apply to this scene: it has no objects for the light to shade; drop it.");
            if (s.PointLightScale is not null && scene.Light.Points.Count == 0)
                throw new ConfigRefusedException("shading.pointLightScale does not apply to this scene: it has no point lights (light.points); drop it, or set shading.lightIntensity for the directional light.");
            if (s.MaxPathDepth is { } depth && depth > RenderSettingsDesc.MaxPathDepthLimit)
                throw new ConfigRefusedException($"shading.maxPathDepth must be from 1 to {RenderSettingsDesc.MaxPathDepthLimit} (got {depth}).");
        }
    }

    private static void CheckTier(IntegratorTier tier, RenderSettingsDesc r, bool deterministic, bool projection, double? budget)
    {
        if (tier == IntegratorTier.Tier0_Preview) return;
        string name = tier.ToString();
        if (r.Transport == TransportMode.AnalyticBend)
            throw new ConfigRefusedException($"{name} refuses transport AnalyticBend: it is a parametric preview with no error bound; use IntegratedField.");
        CheckTierCommon(tier, deterministic, budget);
        if (tier == IntegratorTier.Tier1_ErrorBounded)
        {
            if (r.Integrator is not (IntegratorKind.RKF45 or IntegratorKind.DOPRI5))
                throw new ConfigRefusedException($"{name} needs an embedded error estimate: integrator {r.Integrator} has none; use RKF45 or DOPRI5.");
            if (r.Tolerance > Tier1LoosestTolerance)
                throw new ConfigRefusedException($"{name} refuses tolerance {r.Tolerance.ToString("G", CultureInfo.InvariantCulture)}: above {Tier1LoosestTolerance:G} the per-ray error goal is not meaningful.");
            if (r.MaxSteps > Tier1MaxStepsCap)
                throw new ConfigRefusedException($"{name} caps maxStepsPerRay at {Tier1MaxStepsCap} (got {r.MaxSteps}).");
        }
        else
        {
            bool symplectic = r.Integrator is IntegratorKind.Verlet or IntegratorKind.ImplicitMidpoint;
            bool adaptive = r.Integrator is IntegratorKind.RKF45 or IntegratorKind.DOPRI5;
            if (!symplectic && !(adaptive && projection))
                throw new ConfigRefusedException($"{name} needs the constraint bounded: use a symplectic integrator (Verlet, ImplicitMidpoint), or RKF45/DOPRI5 with raymarch.constraintProjection on (integrator is {r.Integrator}, projection {(projection ? "on" : "off")}).");
        }
    }

    private static string B(bool v) => v ? "true" : "false";
    private static string I(int v) => v.ToString(CultureInfo.InvariantCulture);
    private static string D(double v) => v.ToString("R", CultureInfo.InvariantCulture);
}
