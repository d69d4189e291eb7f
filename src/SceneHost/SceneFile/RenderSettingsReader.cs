using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads "render" with its nested "stepPolicy", "analyticBend" and "fieldGrid".</summary>
internal static class RenderSettingsReader
{
    /// <summary>512³ grid samples of n and ∇n already take about 2 GiB.</summary>
    public const int MaxFieldGridResolution = 512;

    private static readonly IntegratorKind[] Integrators =
        [IntegratorKind.Euler, IntegratorKind.Midpoint, IntegratorKind.RK4, IntegratorKind.RKF45, IntegratorKind.DOPRI5, IntegratorKind.Verlet, IntegratorKind.ImplicitMidpoint];

    /// <summary>
    /// The keys that set how rays are integrated through fields: a scene with a "metric" integrates geodesics with the
    /// metric's own settings (its fields become a medium on the metric), so there they are errors, not silent no-ops.
    /// </summary>
    private static readonly string[] RayKeys = ["integrator", "transport", "transportModel", "tolerance", "stepPolicy", "collisionEveryNSteps",
        "maxSteps", "escapeRadius", "analyticBend"];

    public static RenderSettingsDesc Read(ObjectReader? r, bool metricScene = false, bool atlasScene = false)
    {
        var defaults = new RenderSettingsDesc();
        if (r is null) return defaults;
        if (atlasScene && !metricScene)
            foreach (string key in RayKeys)
                if (r.Has(key))
                    r.ErrorAtKey(key, $"render.{key} does not apply to a scene with an \"atlas\": its light is straight between the mouths and a DOPRI5 geodesic inside them",
                        "remove it; atlas.escapeRadius and atlas.tolerance set what applies");
        if (metricScene)
            foreach (string key in RayKeys)
                if (r.Has(key))
                    r.ErrorAtKey(key, $"render.{key} does not apply to a scene with a \"metric\": its light follows the metric's geodesics",
                        "remove it; the metric's own keys (integrator, tolerance, step, maxSteps, escapeRadius, …) set them");
        ObjectReader? step = r.Object("stepPolicy", "stepPolicy", "the step policy");
        ObjectReader? bend = r.Object("analyticBend", "analyticBend", "the analytic-bend settings");
        ObjectReader? grid = r.Object("fieldGrid", "fieldGrid", "the field-grid settings");

        double? minRead = step?.Number("minStepLength", NumberRule.Positive), maxRead = step?.Number("maxStepLength", NumberRule.Positive);
        double minStep = minRead ?? defaults.MinStepLength, maxStep = maxRead ?? defaults.MaxStepLength;
        if (minStep > maxStep && ObjectReader.Usable(step, "minStepLength", minRead) && ObjectReader.Usable(step, "maxStepLength", maxRead))
            step!.Error(step.Has("minStepLength") ? "minStepLength" : "maxStepLength",
                $"minStepLength ({minStep}) is larger than maxStepLength ({maxStep})", "make minStepLength ≤ maxStepLength");

        double? tolerance = r.Number("tolerance", NumberRule.Positive);
        if (tolerance < RendererCore.Config.ConfigResolver.SmallestTolerance)
            r.Error("tolerance", System.FormattableString.Invariant($"tolerance {tolerance:g} is below {RendererCore.Config.ConfigResolver.SmallestTolerance:g}, the smallest error double precision resolves"),
                System.FormattableString.Invariant($"use a tolerance from {RendererCore.Config.ConfigResolver.SmallestTolerance:g} up (1e-6 to 1e-10 is typical)"));
        return new RenderSettingsDesc
        {
            Integrator = r.Enum("integrator", "integrator", Integrators) ?? defaults.Integrator,
            Transport = r.Enum("transport", "transport mode", [TransportMode.IntegratedField, TransportMode.AnalyticBend]) ?? defaults.Transport,
            TransportModel = r.Enum("transportModel", "transport model", [TransportModel.Grin, TransportModel.GordonGeodesic]) ?? defaults.TransportModel,
            Tolerance = tolerance ?? defaults.Tolerance,
            StepLength = step?.Number("stepLength", NumberRule.Positive) ?? defaults.StepLength,
            MinStepLength = minStep,
            MaxStepLength = maxStep,
            StepAdaptGain = step?.Number("stepAdaptGain", NumberRule.NonNegative) ?? defaults.StepAdaptGain,
            LowCurvatureBoost = step?.Number("lowCurvatureBoost", NumberRule.AtLeastOne) ?? defaults.LowCurvatureBoost,
            CollisionEveryNSteps = r.Integer("collisionEveryNSteps", 1) ?? defaults.CollisionEveryNSteps,
            MaxSteps = r.Integer("maxSteps", 1) ?? defaults.MaxSteps,
            MaxPathDepth = r.Integer("maxPathDepth", 1, RenderSettingsDesc.MaxPathDepthLimit) ?? defaults.MaxPathDepth,
            Shadows = r.Bool("shadows") ?? defaults.Shadows,
            Footprints = r.Bool("footprints") ?? defaults.Footprints,
            EscapeRadius = r.Number("escapeRadius", NumberRule.Positive) ?? defaults.EscapeRadius,
            Seed = r.UInt64("seed") ?? defaults.Seed,
            Exposure = r.Number("exposure", NumberRule.Positive) ?? defaults.Exposure,
            BendBeta = bend?.Number("beta") ?? defaults.BendBeta,
            BendGamma = bend?.Number("gamma", NumberRule.NonNegative) ?? defaults.BendGamma,
            BendScale = bend?.Number("bendScale") ?? defaults.BendScale,
            UseFieldGrid = grid?.Bool("enabled") ?? defaults.UseFieldGrid,
            FieldGridResolution = grid?.Integer("resolution", 2, MaxFieldGridResolution) ?? defaults.FieldGridResolution,
        };
    }
}
