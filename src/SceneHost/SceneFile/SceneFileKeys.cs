using System.Collections.Generic;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// The keys each kind of scene-file object may contain. Table names equal the <c>$defs</c> names of
/// schema/xprimeray-scene-1.schema.json ("scene" is the schema's root); a test keeps the two identical. The metric's
/// tables come from its parameter declarations (<see cref="MetricSceneKeys"/>).
/// </summary>
public static class SceneFileKeys
{
    /// <summary>Table name → allowed keys, in documentation order.</summary>
    public static IReadOnlyDictionary<string, IReadOnlyList<string>> Tables { get; } = new Dictionary<string, IReadOnlyList<string>>
    {
        ["scene"] = ["$schema", "format", "name", "camera", "fields", "materials", "meshes", "objects", "light", "background", "render", "metric", "animation",
                      "atlas"],
        ["animation"] = ["frames", "fps", "tracks"],
        ["track"] = ["target", "interpolation", "center", "keys"],
        ["keyframe"] = ["frame", "value"],
        ["camera"] = ["position", "lookAt", "rotation", "up", "model", "fovY", "aperture", "focusDistance", "viewHeight", "resolution",
                      "samplesPerPixel", "filter", "adaptive"],
        ["filter"] = ["type", "radius"],
        ["adaptive"] = ["minSamples", "noiseTarget"],
        ["field"] = ["name", "model", "shape", "curve", "profile", "a", "b", "c", "rInner", "rOuter", "amplitude",
                     "profileRadius", "n", "flags", "transform", "velocity", "allowSubluminalIndex"],
        ["velocity"] = ["kind", "v", "omega", "center", "axis", "circulation", "coreRadius", "components"],
        ["transform"] = ["position", "rotation", "scale"],
        ["placement"] = ["position", "rotation", "axis"],
        ["material"] = ["type", "baseColor", "emission", "checker", "ior", "interior"],
        ["checker"] = ["color", "scale"],
        ["sphere"] = ["type", "name", "center", "radius", "material"],
        ["box"] = ["type", "name", "center", "size", "rotation", "material"],
        ["plane"] = ["type", "name", "point", "normal", "material"],
        ["disk"] = ["type", "name", "center", "normal", "radius", "innerRadius", "material"],
        ["meshFile"] = ["file"],
        ["mesh"] = ["type", "name", "mesh", "transform", "material"],
        ["light"] = ["direction", "color", "intensity", "ambient", "points"],
        ["pointLight"] = ["position", "color", "intensity", "range", "decay"],
        ["solidBackground"] = ["type", "color", "rotation", "intensity"],
        ["gradientBackground"] = ["type", "top", "bottom", "horizon", "rotation", "intensity"],
        ["celestialBackground"] = ["type", "gridSpacing", "gridColor", "starDensity", "starBrightness", "rotation", "intensity"],
        ["equirectBackground"] = ["type", "file", "rotation", "intensity"],
        ["starsBackground"] = ["type", "color", "stars", "rotation", "intensity"],
        ["star"] = ["direction", "flux"],
        ["render"] = ["integrator", "transport", "transportModel", "tolerance", "stepPolicy", "collisionEveryNSteps", "maxSteps",
                      "maxPathDepth", "shadows", "footprints", "escapeRadius", "seed", "exposure", "analyticBend", "fieldGrid"],
        ["stepPolicy"] = ["stepLength", "minStepLength", "maxStepLength", "stepAdaptGain", "lowCurvatureBoost"],
        ["analyticBend"] = ["beta", "gamma", "bendScale"],
        ["fieldGrid"] = ["enabled", "resolution"],
        ["atlas"] = ["universes", "wormholes", "cameraUniverse", "crossingBudget", "escapeRadius", "tolerance", "compositing", "filmSize", "passage"],
        ["wormhole"] = ["rho", "halfLength", "flareWidth", "a", "b"],
        ["mouth"] = ["universe", "position", "rotation", "scale"],
        ["metric"] = MetricSceneKeys.Level(null),
        ["observer"] = MetricSceneKeys.Level(RendererCore.Scene.MetricParameters.ObserverParameters.Group),
        ["accretionDisk"] = MetricSceneKeys.Level(RendererCore.Scene.MetricParameters.DiskParameters.Group),
    };
}
