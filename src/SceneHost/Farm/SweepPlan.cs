using System;
using System.Collections.Generic;
using System.Globalization;
using System.IO;
using System.Linq;
using System.Text;
using System.Text.Json;
using System.Text.Json.Nodes;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.RenderBackends;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Rendering;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>What every point of a sweep shares: the scene, the axes, the fixed settings and where the images go.</summary>
public sealed record SweepSettings
{
    public required string ScenePath { get; init; }
    public required string OutputFolder { get; init; }
    public required IReadOnlyList<SweepAxis> Axes { get; init; }
    /// <summary><c>--set</c> assignments for every point.</summary>
    public IReadOnlyList<string> FixedSets { get; init; } = [];
    public int? Width { get; init; }
    public int? Height { get; init; }
    public int? SamplesPerPixel { get; init; }
    public ulong? Seed { get; init; }
    public int Threads { get; init; } = Environment.ProcessorCount;
    public BackendMode Backend { get; init; } = BackendMode.Core;
    public ResearchModeConfig Research { get; init; } = new();
    public ToneCurve ToneCurve { get; init; } = ToneCurve.AcesFitted;
    /// <summary>Also write each point's linear image (.pfm beside its PNG).</summary>
    public bool Linear { get; init; }
    /// <summary>The sweep's command line, recorded in every image's provenance.</summary>
    public string? CommandLine { get; init; }
}

/// <summary>One point of a sweep: its values (in axis order), the scene it renders and the render request.</summary>
public sealed record SweepPoint(int Index, IReadOnlyList<string> Values, RenderRequest Request, string ConfigHash, string SceneSha256);

/// <summary>
/// Expands a sweep into render requests and writes its index. Points are numbered in <see cref="SweepAxis.Expand"/> order;
/// point i writes <c>SCENE-iiii.png</c> in the output folder (and <c>scenes/SCENE-iiii.json</c> where a camera key makes a
/// copy of the scene). Every point's configuration is resolved before any render, so a bad value stops the sweep at once.
/// </summary>
public static class SweepPlan
{
    public const string IndexCsv = "index.csv", IndexJson = "index.json";
    /// <summary>Sweeps larger than this are refused (a typo in a value list should not start a million renders).</summary>
    public const int MaxPoints = 100_000;

    /// <exception cref="UsageException">Bad axes or values; the message names the point and key.</exception>
    public static IReadOnlyList<SweepPoint> Prepare(SweepSettings s)
    {
        if (s.Axes.Count == 0) throw new UsageException("a sweep needs at least one --vary KEY=V1,V2,….");
        var twice = s.Axes.GroupBy(a => a.Key).FirstOrDefault(g => g.Count() > 1);
        if (twice is not null) throw new UsageException($"--vary {twice.Key} is given twice; list all its values in one --vary.");
        var fixedKeys = s.FixedSets.Select(a => a.Split('=')[0].Trim()).ToHashSet(StringComparer.Ordinal);
        foreach (SweepAxis a in s.Axes)
            if (fixedKeys.Contains(a.Key)) throw new UsageException($"{a.Key} is both set (--set) and varied (--vary); drop one.");
        long count = s.Axes.Aggregate(1L, (n, a) => n * a.Values.Count);
        if (count > MaxPoints) throw new UsageException($"the sweep has {count} points, more than {MaxPoints}; split it into several sweeps.");
        Directory.CreateDirectory(s.OutputFolder);
        string name = Path.GetFileNameWithoutExtension(s.ScenePath);
        var points = new List<SweepPoint>();
        foreach (string[] values in SweepAxis.Expand(s.Axes))
        {
            int i = points.Count;
            var camera = s.Axes.Select((a, k) => (a.Key, Value: values[k])).Where(kv => SceneVariant.Handles(kv.Key)).ToArray();
            var sets = s.Axes.Select((a, k) => (a.Key, Value: values[k])).Where(kv => !SceneVariant.Handles(kv.Key)).Select(kv => $"{kv.Key}={kv.Value}");
            string scene = camera.Length == 0 ? s.ScenePath : WriteVariant(s, name, i, camera);
            string png = Path.Combine(s.OutputFolder, string.Create(CultureInfo.InvariantCulture, $"{name}-{i:D4}.png"));
            var request = new RenderRequest
            {
                ScenePath = scene, OutputPng = png, OutputLinear = s.Linear ? Path.ChangeExtension(png, ".pfm") : null,
                Width = s.Width, Height = s.Height, SamplesPerPixel = s.SamplesPerPixel, Seed = s.Seed, Threads = s.Threads,
                Backend = s.Backend, Research = s.Research, ToneCurve = s.ToneCurve, CommandLine = s.CommandLine,
                Overrides = ResearchOverrideParser.Parse([.. s.FixedSets, .. sets]),
            };
            EffectiveConfig config;
            try { config = HeadlessRenderer.ResolveConfig(request); }
            catch (UsageException e) { throw new UsageException($"sweep point {i} ({Describe(s.Axes, values)}): {e.Message}"); }
            points.Add(new SweepPoint(i, values, request, config.Hash, config.Values["scene.sha256"]));
        }
        return points;
    }

    private static string WriteVariant(SweepSettings s, string name, int index, (string Key, string Value)[] camera)
    {
        string folder = Path.Combine(s.OutputFolder, "scenes");
        Directory.CreateDirectory(folder);
        string path = Path.Combine(folder, string.Create(CultureInfo.InvariantCulture, $"{name}-{index:D4}.json"));
        string text = SceneVariant.Derive(s.ScenePath, camera);
        // Tasks of an emitted sweep prepare the same plan: an identical copy is left alone.
        if (!File.Exists(path) || File.ReadAllText(path) != text) AtomicFileWriter.Write(path, st => st.Write(Encoding.UTF8.GetBytes(text)));
        return path;
    }

    /// <summary>Writes <c>index.csv</c> and <c>index.json</c> in the output folder (as a set): each image with its values and hashes.</summary>
    public static IReadOnlyList<string> WriteIndex(SweepSettings s, IReadOnlyList<SweepPoint> points)
    {
        string Rel(string p) => Path.GetRelativePath(s.OutputFolder, p);
        var csv = new StringBuilder();
        csv.Append(string.Join(",", new[] { "index", "image" }.Concat(s.Axes.Select(a => a.Key)).Concat(["config_hash", "scene_sha256", "scene"]).Select(Csv))).Append('\n');
        foreach (SweepPoint p in points)
            csv.Append(string.Join(",", new[] { p.Index.ToString(CultureInfo.InvariantCulture), Rel(p.Request.OutputPng) }
                .Concat(p.Values).Concat([p.ConfigHash, p.SceneSha256, p.Request.ScenePath]).Select(Csv))).Append('\n');
        var json = new JsonObject
        {
            ["format"] = "xprimeray-sweep/1",
            ["scene"] = Path.GetFullPath(s.ScenePath),
            ["axes"] = new JsonArray(s.Axes.Select(a => (JsonNode)new JsonObject { ["key"] = a.Key, ["values"] = new JsonArray(a.Values.Select(v => (JsonNode)v).ToArray()) }).ToArray()),
            ["points"] = new JsonArray(points.Select(p =>
            {
                var values = new JsonObject();
                for (int k = 0; k < s.Axes.Count; k++) values[s.Axes[k].Key] = p.Values[k];
                var o = new JsonObject { ["index"] = p.Index, ["image"] = Rel(p.Request.OutputPng) };
                if (p.Request.OutputLinear is { } l) o["linear"] = Rel(l);
                o["values"] = values; o["configHash"] = p.ConfigHash; o["sceneSha256"] = p.SceneSha256; o["scene"] = p.Request.ScenePath;
                return (JsonNode)o;
            }).ToArray()),
        };
        using var set = new OutputSet();
        set.Add(Path.Combine(s.OutputFolder, IndexCsv), Encoding.UTF8.GetBytes(csv.ToString()));
        set.Add(Path.Combine(s.OutputFolder, IndexJson), Encoding.UTF8.GetBytes(json.ToJsonString(new JsonSerializerOptions { WriteIndented = true }) + "\n"));
        set.Commit();
        return set.Paths.ToList();
    }

    /// <summary>
    /// True when point <paramref name="p"/>'s image is already on disk as this sweep would write it: its PNG states the
    /// point's configuration hash (which covers the scene's bytes and every setting), every row rendered and the same tone
    /// curve, and the linear image exists where one is asked for. A re-run sweep keeps such points rather than render them again.
    /// </summary>
    public static bool IsRendered(SweepPoint p)
    {
        if (PngTextReader.TryRead(p.Request.OutputPng) is not { } text) return false;
        if (text.GetValueOrDefault("xprimeray.config_hash") != p.ConfigHash) return false;
        if (text.GetValueOrDefault(Provenance.ToneCurveKey) != p.Request.ToneCurve.ToString()) return false;
        if (text.GetValueOrDefault("xprimeray.rows") is not { } rows || rows.Split('/') is not [var done, var all] || done != all) return false;
        return p.Request.OutputLinear is not { } linear || File.Exists(linear);
    }

    public static string Describe(IReadOnlyList<SweepAxis> axes, IReadOnlyList<string> values) =>
        string.Join(", ", axes.Select((a, k) => $"{a.Key}={values[k]}"));

    private static string Csv(string field) =>
        field.IndexOfAny([',', '"', '\n', '\r']) < 0 ? field : "\"" + field.Replace("\"", "\"\"") + "\"";
}
