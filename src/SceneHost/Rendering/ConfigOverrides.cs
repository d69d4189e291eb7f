using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Integrators;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>One side of <c>xprimeray compare</c>: a backend, a thread count and the scene with KEY=VALUE overrides applied.</summary>
public sealed record ConfiguredRender(SceneDescription Scene, BackendMode Backend, int Threads, string Label);

/// <summary>Applies <c>KEY=VALUE</c> overrides (the compare command's --a/--b) to a scene and render configuration.</summary>
public static class ConfigOverrides
{
    /// <summary>Keys accepted, with what each sets.</summary>
    public static IReadOnlyDictionary<string, string> Keys { get; } = new Dictionary<string, string>(StringComparer.Ordinal)
    {
        ["backend"] = "legacy | core",
        ["threads"] = "worker threads",
        ["integrator"] = "Euler | Midpoint | RK4 | RKF45 | DOPRI5 | Verlet | ImplicitMidpoint",
        ["transport"] = "IntegratedField | AnalyticBend",
        ["tolerance"] = "adaptive integrators' local error tolerance",
        ["stepLength"] = "nominal step length",
        ["minStepLength"] = "smallest step", ["maxStepLength"] = "largest step",
        ["collisionEveryNSteps"] = "steps per segment",
        ["maxSteps"] = "step limit per ray",
        ["escapeRadius"] = "escape radius",
        ["fieldGrid"] = "true | false: use the cached FieldGrid3D",
        ["fieldGridResolution"] = "nodes on the longest axis of the field grid",
        ["spp"] = "samples per pixel", ["seed"] = "sample-stream seed",
        ["width"] = "film width", ["height"] = "film height",
    };

    public static ConfiguredRender Apply(SceneDescription scene, IEnumerable<string> assignments, string label, int defaultThreads)
    {
        BackendMode backend = BackendMode.Core;
        int threads = defaultThreads;
        RenderSettingsDesc r = scene.Render;
        CameraDesc c = scene.Camera;
        foreach (string item in assignments)
        {
            var (key, value) = ValueParsing.Split(item, $"--{label}", string.Join(", ", Keys.Keys));
            switch (key)
            {
                case "backend": backend = Parse(key, value, v => BackendSelector.Parse(v)); break;
                case "threads": threads = Positive(key, value); break;
                case "integrator": r = r with { Integrator = Parse(key, value, ValueParsing.EnumName<IntegratorKind>) }; break;
                case "transport": r = r with { Transport = Parse(key, value, ValueParsing.EnumName<TransportMode>) }; break;
                case "tolerance": r = r with { Tolerance = PositiveReal(key, value) }; break;
                case "stepLength": r = r with { StepLength = PositiveReal(key, value) }; break;
                case "minStepLength": r = r with { MinStepLength = PositiveReal(key, value) }; break;
                case "maxStepLength": r = r with { MaxStepLength = PositiveReal(key, value) }; break;
                case "collisionEveryNSteps": r = r with { CollisionEveryNSteps = Positive(key, value) }; break;
                case "maxSteps": r = r with { MaxSteps = Positive(key, value) }; break;
                case "escapeRadius": r = r with { EscapeRadius = PositiveReal(key, value) }; break;
                case "fieldGrid": r = r with { UseFieldGrid = Parse(key, value, bool.Parse) }; break;
                case "fieldGridResolution": r = r with { FieldGridResolution = Positive(key, value) }; break;
                case "spp": c = c with { SamplesPerPixel = Positive(key, value) }; break;
                case "seed": r = r with { Seed = ValueParsing.Seed(key, value, Keys[key]) }; break;
                case "width": c = c with { Width = FilmSize(key, value) }; break;
                case "height": c = c with { Height = FilmSize(key, value) }; break;
                default: throw new UsageException($"--{label}: unknown key '{key}'; keys: {string.Join(", ", Keys.Keys)}.");
            }
        }
        if (r.MinStepLength > r.MaxStepLength) throw new UsageException($"--{label}: minStepLength must not exceed maxStepLength.");
        return new ConfiguredRender(scene with { Render = r, Camera = c }, backend, threads, label);
    }

    private static T Parse<T>(string key, string value, Func<string, T> parse) => ValueParsing.Parse(key, value, Keys[key], parse);

    private static int Positive(string key, string value) => ValueParsing.Positive(key, value, Keys[key]);

    private static int FilmSize(string key, string value)
    {
        int v = Positive(key, value);
        return v <= 16384 ? v : throw new UsageException($"{key} must be at most 16384 (got {value}), as for render.");
    }

    private static double PositiveReal(string key, string value) => ValueParsing.PositiveReal(key, value, Keys[key]);
}
