using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.RendererCore.Film;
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
        var a = new Option<string[]>("--a") { Description = "Overrides for render A, KEY=VALUE (repeatable). Keys: " + string.Join(", ", ConfigOverrides.Keys.Keys) + ".", AllowMultipleArgumentsPerToken = true };
        var b = new Option<string[]>("--b") { Description = "Overrides for render B, KEY=VALUE (repeatable).", AllowMultipleArgumentsPerToken = true };
        var output = new Option<string?>("--output", "-o") { Description = "Difference image PNG (heat map of |A − B|, magenta where only one side hit geometry)." };
        var json = new Option<bool>("--json") { Description = "Print the metrics as JSON." };
        var command = new Command("compare", "Render a scene with two backends or configurations and measure the difference.") { scene, a, b, output, json };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string path = parse.GetValue(scene)!;
            if (!File.Exists(path)) throw new UsageException($"scene file '{path}' does not exist.");
            string? diffPath = parse.GetValue(output);
            if (diffPath is not null) OutputPathCheck.EnsureWritable(diffPath);
            var loaded = SceneLoading.Load(path);
            ConfiguredRender ra = ConfigOverrides.Apply(loaded, parse.GetValue(a) ?? [], "a", Environment.ProcessorCount);
            ConfiguredRender rb = ConfigOverrides.Apply(loaded, parse.GetValue(b) ?? [], "b", Environment.ProcessorCount);
            if (ra.Scene.Camera.Width != rb.Scene.Camera.Width || ra.Scene.Camera.Height != rb.Scene.Camera.Height)
                throw new UsageException("A and B must render at the same resolution to be compared.");
            CompareResult result = CompareBackend.Run(Side(ra), Side(rb));
            if (diffPath is not null)
            {
                byte[] rgb = ToneMapper.Map(result.DifferenceImage, ToneMapSettings.Default, out _);
                PngEncoder.WriteFile(diffPath, rgb, result.A.Width, result.A.Height, 3);
            }
            if (parse.GetValue(json)) WriteJson(result, ra, rb); else WriteText(result, ra, rb, diffPath);
            return ExitCodes.Ok;
        }));
        return command;
    }

    private static CompareSide Side(ConfiguredRender r) =>
        new(r.Label, r.Scene, BackendSelector.Create(r.Backend), new RenderOptions { Threads = r.Threads });

    private static void WriteJson(CompareResult r, ConfiguredRender a, ConfiguredRender b) => JsonOutput.Write(w =>
    {
        CompareMetrics m = r.Metrics;
        w.WriteStartObject();
        w.WriteString("a_backend", a.Backend.ToString());
        w.WriteString("b_backend", b.Backend.ToString());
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

    private static void WriteText(CompareResult r, ConfiguredRender a, ConfiguredRender b, string? diffPath)
    {
        var inv = CultureInfo.InvariantCulture;
        CompareMetrics m = r.Metrics;
        Console.WriteLine($"A: {a.Backend} backend, B: {b.Backend} backend, {r.A.Width}x{r.A.Height}");
        Console.WriteLine(string.Create(inv, $"RMSE {m.Rmse:G6}, PSNR {(double.IsPositiveInfinity(m.Psnr) ? "∞ (identical)" : m.Psnr.ToString("F2", inv) + " dB")}, max |A−B| {m.MaxAbsDifference:G6}, hit-mask mismatches {m.HitMaskMismatches}/{m.Pixels}"));
        foreach (var (k, v) in m.StageTimeRatio) Console.WriteLine(string.Create(inv, $"  {k}: A/B time {v:F2}"));
        if (diffPath is not null) Console.WriteLine($"wrote {diffPath}");
    }
}
