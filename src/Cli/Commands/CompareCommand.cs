using System;
using System.Collections.Generic;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Telemetry;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray compare SCENE --a KEY=VALUE… --b KEY=VALUE… [-o DIFF.png] [--json]</c>.</summary>
internal static class CompareCommand
{
    public static Command Create()
    {
        var scene = new Argument<string>("scene") { Description = "Scene file rendered twice." };
        var a = new Option<string[]>("--a") { Description = "Overrides for render A, KEY=VALUE (repeatable). Keys: " + string.Join(", ", ConfigOverrides.Keys.Keys) + ", and every render --set key (GROUP.KEY, metric.KEY).", AllowMultipleArgumentsPerToken = true };
        var b = new Option<string[]>("--b") { Description = "Overrides for render B, KEY=VALUE (repeatable).", AllowMultipleArgumentsPerToken = true };
        var output = new Option<string?>("--output", "-o") { Description = "Difference image PNG (heat map of |A − B|, magenta where only one side hit geometry)." };
        var json = new Option<bool>("--json") { Description = "Print the metrics as JSON." };
        var confine = new Option<bool>("--confine") { Description = "Refuse files the scene references outside its folder (absolute paths, ../, res://../, links leading out): for rendering scenes written by others." };
        var command = new Command("compare", "Render a scene with two backends or configurations and measure the difference.") { scene, a, b, output, json, confine };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string path = parse.GetValue(scene)!;
            if (!File.Exists(path)) throw new UsageException($"scene file '{path}' does not exist.");
            string? diffPath = parse.GetValue(output);
            if (diffPath is not null) OutputPathCheck.EnsureWritable(diffPath);
            bool confined = parse.GetValue(confine);
            var loaded = HeadlessRenderer.LoadScene(path, null, confined);
            ConfiguredRender ra = ConfigOverrides.Apply(loaded, parse.GetValue(a) ?? [], "a", Environment.ProcessorCount);
            ConfiguredRender rb = ConfigOverrides.Apply(loaded, parse.GetValue(b) ?? [], "b", Environment.ProcessorCount);
            // Both sides resolve and render exactly as `render` would with these settings.
            EffectiveConfig ca = Resolve(path, ra, confined), cb = Resolve(path, rb, confined);
            if (ca.Scene.Camera.Width != cb.Scene.Camera.Width || ca.Scene.Camera.Height != cb.Scene.Camera.Height)
                throw new UsageException("A and B must render at the same resolution to be compared.");
            var (statsA, statsB) = (new RenderStats(), new RenderStats());
            FilmBuffer filmA = SceneHost.SceneFile.EntityLocator.Located(path, () => HeadlessRenderer.RenderFilm(ca, ra.Backend, ra.Threads, null, statsA).Film);
            FilmBuffer filmB = SceneHost.SceneFile.EntityLocator.Located(path, () => HeadlessRenderer.RenderFilm(cb, rb.Backend, rb.Threads, null, statsB).Film);
            CompareResult result = CompareBackend.Compare(filmA, filmB, statsA, statsB);
            if (diffPath is not null)
            {
                byte[] rgb = ToneMapper.Map(result.DifferenceImage, ToneMapSettings.Default, out _);
                PngEncoder.WriteFile(diffPath, rgb, result.A.Width, result.A.Height, 3);
            }
            if (parse.GetValue(json)) WriteJson(result, ra, rb, ca, cb); else WriteText(result, ra, rb, ca, cb, diffPath);
            return ExitCodes.Ok;
        }));
        return command;
    }

    private static EffectiveConfig Resolve(string path, ConfiguredRender side, bool confine) =>
        HeadlessRenderer.ResolveConfig(new RenderRequest { ScenePath = path, OutputPng = "", Overrides = side.Overrides, Threads = side.Threads, Backend = side.Backend, Confine = confine });

    /// <summary>The effective settings in which A and B differ, as "key: a → b".</summary>
    private static IEnumerable<(string Key, string A, string B)> Differences(EffectiveConfig a, EffectiveConfig b) =>
        a.Values.Keys.Union(b.Values.Keys).Order(StringComparer.Ordinal)
            .Select(k => (k, a.Values.GetValueOrDefault(k, "—"), b.Values.GetValueOrDefault(k, "—")))
            .Where(d => d.Item2 != d.Item3);

    private static void WriteJson(CompareResult r, ConfiguredRender a, ConfiguredRender b, EffectiveConfig ca, EffectiveConfig cb) => JsonOutput.Write(w =>
    {
        CompareMetrics m = r.Metrics;
        w.WriteStartObject();
        w.WriteString("a_backend", a.Backend.ToString());
        w.WriteString("b_backend", b.Backend.ToString());
        w.WriteString("a_config_hash", ca.Hash);
        w.WriteString("b_config_hash", cb.Hash);
        w.WriteStartObject("config_differences");
        foreach (var (key, va, vb) in Differences(ca, cb))
        {
            w.WriteStartObject(key);
            w.WriteString("a", va);
            w.WriteString("b", vb);
            w.WriteEndObject();
        }
        w.WriteEndObject();
        w.WriteNumber("pixels", m.Pixels);
        w.WriteNumber("rmse", m.Rmse);
        if (double.IsPositiveInfinity(m.Psnr)) w.WriteString("psnr_db", "inf"); else w.WriteNumber("psnr_db", m.Psnr);
        w.WriteNumber("max_abs_difference", m.MaxAbsDifference);
        w.WriteNumber("hit_mask_mismatches", m.HitMaskMismatches);
        w.WriteStartObject("stage_time_ratio_a_over_b");
        foreach (var (k, v) in m.StageTimeRatio) w.WriteNumber(k, v);
        w.WriteEndObject();
        w.WriteEndObject();
    });

    private static void WriteText(CompareResult r, ConfiguredRender a, ConfiguredRender b, EffectiveConfig ca, EffectiveConfig cb, string? diffPath)
    {
        var inv = CultureInfo.InvariantCulture;
        CompareMetrics m = r.Metrics;
        Console.WriteLine($"A: {a.Backend} backend, config {ca.Hash}; B: {b.Backend} backend, config {cb.Hash}; {r.A.Width}x{r.A.Height}");
        foreach (var (key, va, vb) in Differences(ca, cb)) Console.WriteLine($"  {key}: {va} (A) vs {vb} (B)");
        Console.WriteLine(string.Create(inv, $"RMSE {m.Rmse:G6}, PSNR {(double.IsPositiveInfinity(m.Psnr) ? "∞ (identical)" : m.Psnr.ToString("F2", inv) + " dB")}, max |A−B| {m.MaxAbsDifference:G6}, hit-mask mismatches {m.HitMaskMismatches}/{m.Pixels}"));
        foreach (var (k, v) in m.StageTimeRatio) Console.WriteLine(string.Create(inv, $"  {k}: A/B time {v:F2}"));
        if (r.StatsA.Pass2Summary is { } pass2A) Console.WriteLine($"  A: {pass2A}");
        if (r.StatsB.Pass2Summary is { } pass2B) Console.WriteLine($"  B: {pass2B}");
        if (diffPath is not null) Console.WriteLine($"wrote {diffPath}");
    }
}
