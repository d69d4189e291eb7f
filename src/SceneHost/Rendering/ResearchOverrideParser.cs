using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Integrators;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Parses <c>--set GROUP.KEY=VALUE</c> into <see cref="ResearchModeOverrides"/> (group and key names as in the effective config).</summary>
public static class ResearchOverrideParser
{
    public static IReadOnlyDictionary<string, string> Keys { get; } = new Dictionary<string, string>(StringComparer.Ordinal)
    {
        ["film.width"] = "pixels", ["film.height"] = "pixels", ["film.spp"] = "samples per pixel", ["film.seed"] = "whole number ≥ 0",
        ["film.exposure"] = "positive number", ["film.footprints"] = "true | false", ["film.camera"] = RendererCore.CameraModel.FilmCamera.Names.Replace(", ", " | "),
        ["broadphase.maxSegmentsPerRay"] = "whole number ≥ 1",
        ["raymarch.integrator"] = "Euler | Midpoint | RK4 | RKF45 | DOPRI5 | Verlet | ImplicitMidpoint", ["raymarch.tolerance"] = "positive number",
        ["raymarch.stepLength"] = "positive number", ["raymarch.dtMin"] = "positive number", ["raymarch.dtMax"] = "positive number",
        ["raymarch.maxStepsPerRay"] = "whole number ≥ 1", ["raymarch.collisionEveryNSteps"] = "whole number ≥ 1",
        ["raymarch.escapeRadius"] = "positive number", ["raymarch.constraintProjection"] = "true | false",
        ["raymarch.transport"] = "IntegratedField | AnalyticBend",
        ["raymarch.transportModel"] = "Grin | GordonGeodesic",
        ["raymarch.fieldGrid"] = "true | false", ["raymarch.fieldGridResolution"] = "whole number in 2..512",
        ["softgate.enabled"] = "true | false", ["softgate.maxProbesPerPixel"] = "whole number ≥ 1",
        ["budget.rowsPerBand"] = "whole number ≥ 1", ["budget.timeBudgetSeconds"] = "positive number",
        ["debug.strictInvariants"] = "true | false",
        ["atlas.compositing"] = "perRay | film", ["atlas.passage"] = "integrated | tabled",
        ["shading.shadows"] = "true | false", ["shading.maxPathDepth"] = "whole number in 1..64",
        ["shading.lightIntensity"] = "number ≥ 0", ["shading.ambient"] = "number ≥ 0", ["shading.pointLightScale"] = "number ≥ 0",
        [MetricKeys] = "a metric scene's own settings, named as in its \"metric\" object (metric.tolerance, metric.spin, metric.observer.kind, metric.disk.innerRadius…; docs/SCENE_FORMAT.md)",
    };

    private static double NonNegative(string key, string value, string expected)
    {
        double v = ValueParsing.Real(key, value, expected);
        if (!(v >= 0) || !double.IsFinite(v)) throw new UsageException($"{key} must be a number ≥ 0 (got {value})."); 
        return v;
    }

    /// <summary>A camera model from its scene-file name (any letter case).</summary>
    public static RendererCore.Scene.CameraModelKind CameraModelName(string value) =>
        RendererCore.CameraModel.FilmCamera.Parse(value) ?? throw new FormatException($"'{value}' is not a camera model.");

    /// <summary>An atlas compositing mode from its scene-file name (any letter case).</summary>
    public static RendererCore.Scene.AtlasCompositing CompositingName(string value) =>
        string.Equals(value, "perRay", StringComparison.OrdinalIgnoreCase) ? RendererCore.Scene.AtlasCompositing.PerRay
        : string.Equals(value, "film", StringComparison.OrdinalIgnoreCase) ? RendererCore.Scene.AtlasCompositing.Film
        : throw new FormatException($"'{value}' is not a compositing mode.");

    /// <summary>An atlas ball passage from its scene-file name (any letter case).</summary>
    public static RendererCore.Scene.AtlasPassage PassageName(string value) =>
        string.Equals(value, "integrated", StringComparison.OrdinalIgnoreCase) ? RendererCore.Scene.AtlasPassage.Integrated
        : string.Equals(value, "tabled", StringComparison.OrdinalIgnoreCase) ? RendererCore.Scene.AtlasPassage.Tabled
        : throw new FormatException($"'{value}' is not a ball passage.");

    /// <summary>The key family of a metric scene's settings: <c>metric.</c> then the scene file's key.</summary>
    public const string MetricKeys = "metric.KEY";

    public static ResearchModeOverrides Parse(IEnumerable<string> assignments)
    {
        var o = new ResearchModeOverrides();
        string hint = string.Join(", ", Keys.Keys);
        foreach (string item in assignments)
        {
            var (key, value) = ValueParsing.Split(item, "--set", hint);
            if (key.StartsWith("metric.", StringComparison.Ordinal) && key.Length > "metric.".Length)
            {
                // Checked against the scene's metric type once it is known (ConfigResolver, through the metric's declarations).
                o = o with { Metric = new MetricSettingOverrides { Settings = [.. o.Metric.Settings, new(key["metric.".Length..], value)] } };
                continue;
            }
            if (!Keys.TryGetValue(key, out string? expected)) throw new UsageException($"--set: unknown key '{key}'; keys: {hint}.");
            o = key switch
            {
                "film.width" => o with { Film = o.Film with { Width = ValueParsing.Positive(key, value, expected) } },
                "film.height" => o with { Film = o.Film with { Height = ValueParsing.Positive(key, value, expected) } },
                "film.spp" => o with { Film = o.Film with { SamplesPerPixel = ValueParsing.Positive(key, value, expected) } },
                "film.seed" => o with { Film = o.Film with { Seed = ValueParsing.Seed(key, value, expected) } },
                "film.camera" => o with { Film = o.Film with { CameraModel = ValueParsing.Parse(key, value, expected, CameraModelName) } },
                "film.exposure" => o with { Film = o.Film with { Exposure = ValueParsing.PositiveReal(key, value, expected) } },
                "film.footprints" => o with { Film = o.Film with { Footprints = ValueParsing.Parse(key, value, expected, bool.Parse) } },
                "broadphase.maxSegmentsPerRay" => o with { Broadphase = o.Broadphase with { MaxSegmentsPerRay = ValueParsing.Positive(key, value, expected) } },
                "raymarch.integrator" => o with { RayMarch = o.RayMarch with { Integrator = ValueParsing.Parse(key, value, expected, ValueParsing.EnumName<IntegratorKind>) } },
                "raymarch.tolerance" => o with { RayMarch = o.RayMarch with { Tolerance = ValueParsing.PositiveReal(key, value, expected) } },
                "raymarch.stepLength" => o with { RayMarch = o.RayMarch with { StepLength = ValueParsing.PositiveReal(key, value, expected) } },
                "raymarch.dtMin" => o with { RayMarch = o.RayMarch with { DtMin = ValueParsing.PositiveReal(key, value, expected) } },
                "raymarch.dtMax" => o with { RayMarch = o.RayMarch with { DtMax = ValueParsing.PositiveReal(key, value, expected) } },
                "raymarch.maxStepsPerRay" => o with { RayMarch = o.RayMarch with { MaxStepsPerRay = ValueParsing.Positive(key, value, expected) } },
                "raymarch.collisionEveryNSteps" => o with { RayMarch = o.RayMarch with { CollisionEveryNSteps = ValueParsing.Positive(key, value, expected) } },
                "raymarch.escapeRadius" => o with { RayMarch = o.RayMarch with { EscapeRadius = ValueParsing.PositiveReal(key, value, expected) } },
                "raymarch.transport" => o with { RayMarch = o.RayMarch with { Transport = ValueParsing.Parse(key, value, expected, ValueParsing.EnumName<XPrimeRay.RendererCore.Scene.TransportMode>) } },
                "raymarch.fieldGrid" => o with { RayMarch = o.RayMarch with { FieldGrid = ValueParsing.Parse(key, value, expected, bool.Parse) } },
                "raymarch.fieldGridResolution" => o with { RayMarch = o.RayMarch with { FieldGridResolution = ValueParsing.Positive(key, value, expected) } },
                "raymarch.transportModel" => o with { RayMarch = o.RayMarch with { TransportModel = ValueParsing.Parse(key, value, expected, ValueParsing.EnumName<XPrimeRay.RendererCore.Scene.TransportModel>) } },
                "raymarch.constraintProjection" => o with { RayMarch = o.RayMarch with { ConstraintProjection = ValueParsing.Parse(key, value, expected, bool.Parse) } },
                "softgate.enabled" => o with { SoftGate = o.SoftGate with { Enabled = ValueParsing.Parse(key, value, expected, bool.Parse) } },
                "softgate.maxProbesPerPixel" => o with { SoftGate = o.SoftGate with { MaxProbesPerPixel = ValueParsing.Positive(key, value, expected) } },
                "budget.rowsPerBand" => o with { Budget = o.Budget with { RowsPerBand = ValueParsing.Positive(key, value, expected) } },
                "budget.timeBudgetSeconds" => o with { Budget = o.Budget with { TimeBudgetSeconds = ValueParsing.PositiveReal(key, value, expected) } },
                "atlas.passage" => o with { Atlas = o.Atlas with { Passage = ValueParsing.Parse(key, value, expected, PassageName) } },
                "atlas.compositing" => o with { Atlas = o.Atlas with { Compositing = ValueParsing.Parse(key, value, expected, CompositingName) } },
                "debug.strictInvariants" => o with { Debug = o.Debug with { StrictInvariants = ValueParsing.Parse(key, value, expected, bool.Parse) } },
                "shading.shadows" => o with { Shading = o.Shading with { Shadows = ValueParsing.Parse(key, value, expected, bool.Parse) } },
                "shading.maxPathDepth" => o with { Shading = o.Shading with { MaxPathDepth = ValueParsing.Positive(key, value, expected) } },
                "shading.lightIntensity" => o with { Shading = o.Shading with { LightIntensity = NonNegative(key, value, expected) } },
                "shading.ambient" => o with { Shading = o.Shading with { Ambient = NonNegative(key, value, expected) } },
                "shading.pointLightScale" => o with { Shading = o.Shading with { PointLightScale = NonNegative(key, value, expected) } },
                _ => throw new UsageException($"--set: unknown key '{key}'."),
            };
        }
        return o;
    }
}
