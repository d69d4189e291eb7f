using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.Sampling;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary><c>render --quality</c>: a documented set of film and integration settings over the scene's own.</summary>
public enum RenderQuality
{
    /// <summary>One centre sample per pixel, box filter, no adaptive sampling; the scene's integration settings.</summary>
    Draft,
    /// <summary>
    /// Adaptive sampling (8 samples at least, up to <see cref="RenderQualityPresets.FinalSamples"/> = 64, noise target 2 %),
    /// Gaussian filter of radius 1.5 px, and the integration tolerance tightened to 1e-8 (GRIN, adaptive integrators) or
    /// 1e-9 (metric scenes), never loosened.
    /// </summary>
    Final,
}

/// <summary>The override layer of each <see cref="RenderQuality"/> for a given scene (only settings that apply to it).</summary>
public static class RenderQualityPresets
{
    /// <summary>Final's sample cap per pixel.</summary>
    public const int FinalSamples = 64;
    /// <summary>Final's least samples before a pixel may stop (fewer when --spp caps lower).</summary>
    public const int FinalMinSamples = 8;
    /// <summary>Final's relative noise target: 2 % standard error of a pixel's mean luminance.</summary>
    public const double FinalNoiseTarget = 0.02;
    public const double FinalGrinTolerance = 1e-8, FinalMetricTolerance = 1e-9;

    /// <param name="scene">The loaded scene (its integrator decides whether a tolerance applies).</param>
    /// <param name="quality">The preset.</param>
    /// <param name="samplesPerPixel">--spp when given: final's minimum then is at most that.</param>
    public static ResearchModeOverrides For(SceneDescription scene, RenderQuality quality, int? samplesPerPixel)
    {
        if (quality == RenderQuality.Draft)
            return new ResearchModeOverrides { Film = new FilmOverrides { SamplesPerPixel = 1, Filter = PixelFilter.Box, Adaptive = AdaptiveSampling.Off } };
        int cap = samplesPerPixel ?? FinalSamples;
        var film = new FilmOverrides
        {
            SamplesPerPixel = FinalSamples,
            Filter = new PixelFilter(FilterKind.Gaussian, PixelFilter.DefaultRadius(FilterKind.Gaussian)),
            Adaptive = cap >= 2 ? new AdaptiveSampling(Math.Min(FinalMinSamples, cap), FinalNoiseTarget) : AdaptiveSampling.Off,
        };
        if (scene.Metric is { } m)
        {
            var settings = new List<KeyValuePair<string, string>>();
            if (m.Tolerance > FinalMetricTolerance) settings.Add(new("tolerance", FinalMetricTolerance.ToString("R", System.Globalization.CultureInfo.InvariantCulture)));
            return new ResearchModeOverrides { Film = film, Metric = new MetricSettingOverrides { Settings = settings } };
        }
        bool adaptiveIntegrator = scene.Render.Integrator is IntegratorKind.RKF45 or IntegratorKind.DOPRI5
            && scene.Render.Transport == TransportMode.IntegratedField && scene.Render.TransportModel == TransportModel.Grin;
        return new ResearchModeOverrides
        {
            Film = film,
            RayMarch = adaptiveIntegrator && scene.Render.Tolerance > FinalGrinTolerance ? new RayMarchOverrides { Tolerance = FinalGrinTolerance } : new RayMarchOverrides(),
        };
    }
}
