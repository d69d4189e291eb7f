using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>One side of <c>xprimeray compare</c>: a backend, a thread count and the Research Mode overrides of its configuration.</summary>
public sealed record ConfiguredRender(ResearchModeOverrides Overrides, BackendMode Backend, int Threads, string Label);

/// <summary>
/// The compare command's <c>--a</c>/<c>--b</c> KEY=VALUE: <c>backend</c> and <c>threads</c>, every <c>--set</c> key
/// (GROUP.KEY, <c>metric.KEY</c> included), and short names that map onto the setting that governs the scene's rays —
/// <c>tolerance</c> is <c>metric.tolerance</c> in a metric scene and <c>raymarch.tolerance</c> otherwise — so both sides
/// resolve through the same configuration as <c>render</c> and a key the scene does not use is refused, not ignored.
/// </summary>
public static class ConfigOverrides
{
    /// <summary>Short keys, with what each sets.</summary>
    public static IReadOnlyDictionary<string, string> Keys { get; } = new Dictionary<string, string>(StringComparer.Ordinal)
    {
        ["backend"] = "legacy | core | gpu",
        ["threads"] = "worker threads",
        ["integrator"] = "raymarch.integrator, or metric.integrator in a metric scene",
        ["tolerance"] = "raymarch.tolerance, or metric.tolerance",
        ["stepLength"] = "raymarch.stepLength, or metric.step",
        ["maxSteps"] = "raymarch.maxStepsPerRay, or metric.maxSteps",
        ["escapeRadius"] = "raymarch.escapeRadius, or metric.escapeRadius",
        ["minStepLength"] = "raymarch.dtMin", ["maxStepLength"] = "raymarch.dtMax",
        ["collisionEveryNSteps"] = "raymarch.collisionEveryNSteps",
        ["transport"] = "raymarch.transport: IntegratedField | AnalyticBend",
        ["fieldGrid"] = "raymarch.fieldGrid: true | false", ["fieldGridResolution"] = "raymarch.fieldGridResolution",
        ["spp"] = "film.spp", ["seed"] = "film.seed", ["width"] = "film.width", ["height"] = "film.height", ["camera"] = "film.camera",
    };

    public static ConfiguredRender Apply(SceneDescription scene, IEnumerable<string> assignments, string label, int defaultThreads)
    {
        BackendMode backend = BackendMode.Core;
        int threads = defaultThreads;
        var settings = new List<string>();
        bool metric = scene.Metric is not null;
        foreach (string item in assignments)
        {
            var (key, value) = ValueParsing.Split(item, $"--{label}", string.Join(", ", Keys.Keys));
            switch (key)
            {
                case "backend": backend = ValueParsing.Parse(key, value, Keys[key], BackendSelector.Parse); break;
                case "threads": threads = ValueParsing.Positive(key, value, Keys[key]); break;
                default:
                    string setting = key.Contains('.') ? key : Canonical(key, metric)
                        ?? throw new UsageException($"--{label}: unknown key '{key}'; keys: {string.Join(", ", Keys.Keys)}, or any render --set key (GROUP.KEY, metric.KEY).");
                    settings.Add($"{setting}={value}");
                    break;
            }
        }
        return new ConfiguredRender(ResearchOverrideParser.Parse(settings), backend, threads, label);
    }

    private static string? Canonical(string key, bool metric) => key switch
    {
        "integrator" => metric ? "metric.integrator" : "raymarch.integrator",
        "tolerance" => metric ? "metric.tolerance" : "raymarch.tolerance",
        "stepLength" => metric ? "metric.step" : "raymarch.stepLength",
        "maxSteps" => metric ? "metric.maxSteps" : "raymarch.maxStepsPerRay",
        "escapeRadius" => metric ? "metric.escapeRadius" : "raymarch.escapeRadius",
        "minStepLength" => "raymarch.dtMin",
        "maxStepLength" => "raymarch.dtMax",
        "collisionEveryNSteps" => "raymarch.collisionEveryNSteps",
        "transport" => "raymarch.transport",
        "fieldGrid" => "raymarch.fieldGrid",
        "fieldGridResolution" => "raymarch.fieldGridResolution",
        "spp" => "film.spp", "seed" => "film.seed", "width" => "film.width", "height" => "film.height", "camera" => "film.camera",
        _ => null,
    };
}
