using System;
using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Reads a scene's "atlas": the other universes (scene files, each with its own objects, sky and light) and the wormholes
/// joining them, each with a mouth in each of two universes. Only the root scene may declare universes, so scene files
/// cannot include each other in a loop.
/// </summary>
internal static class AtlasReader
{
    public const string Key = "atlas";

    /// <summary>Set while a universe's scene file is being read (its own "atlas" is an error, and is not followed).</summary>
    [ThreadStatic] private static bool _readingUniverse;

    public static AtlasDesc? Read(ObjectReader? a, string baseDirectory, SceneLoadOptions options, bool hasMetric, bool hasFields)
    {
        if (a is null) return null;
        if (_readingUniverse)
        {
            a.Diagnostics.Error(a.Node, "a universe's scene file declares an atlas of its own",
                "declare every universe and wormhole in the root scene's \"atlas\", and remove this one");
            return null;
        }
        if (hasMetric)
            a.Diagnostics.Error(a.Node, "a scene with an \"atlas\" cannot also have a \"metric\": its light is curved only inside wormhole mouths",
                "remove \"metric\" (or the atlas)");
        if (hasFields)
            a.Diagnostics.Error(a.Node, "a scene with an \"atlas\" cannot have \"fields\": light between the mouths travels in straight lines",
                "remove \"fields\" (or the atlas)");
        var universes = new List<SceneDescription>();
        IReadOnlyList<JsonNode> files = a.Array("universes", "[ \"far-side.json\" ]") ?? [];
        for (int i = 0; i < files.Count; i++)
            if (Universe(files[i], i + 1, a.Diagnostics, baseDirectory, options) is { } u) universes.Add(u);
        int count = files.Count + 1;
        var wormholes = new List<WormholeDesc>();
        IReadOnlyList<JsonNode>? list = a.Array("wormholes", "[ { \"a\": { \"universe\": 0 }, \"b\": { \"universe\": 1 } } ]");
        if (list is null || list.Count == 0)
            a.Error("wormholes", "an atlas needs at least one wormhole", "add \"wormholes\": [ { \"a\": { \"universe\": 0 }, \"b\": { \"universe\": 1 } } ]");
        foreach (JsonNode w in list ?? [])
            if (Wormhole(ObjectReader.Open(w, "wormhole", "a wormhole", a.Diagnostics), count, w.Path) is { } desc) wormholes.Add(desc);
        (AtlasCompositing compositing, int filmWidth, int filmHeight) = Compositing(a);
        int camera = a.Integer("cameraUniverse", 0) ?? 0;
        if (camera >= count) a.Error("cameraUniverse", $"the camera's universe {camera} does not exist: there are {count} (0 … {count - 1})", "use 0 (this scene) or the number of a listed universe");
        return new AtlasDesc
        {
            Universes = universes,
            Wormholes = wormholes,
            CameraUniverse = camera,
            CrossingBudget = a.Integer("crossingBudget", 0, 1024) ?? 16,
            EscapeRadius = a.Number("escapeRadius", NumberRule.Positive) ?? 1e4,
            Tolerance = a.Number("tolerance", NumberRule.Positive) ?? 1e-9,
            Compositing = compositing,
            Passage = a.Get("passage") is { } passage && JsonValueReader.Choice(passage, a.Diagnostics, "passage", PassageNames) is { } p
                ? (AtlasPassage)Array.IndexOf(PassageNames, p) : null,
            FilmWidth = filmWidth,
            FilmHeight = filmHeight,
        };
    }

    /// <summary>Names of <see cref="AtlasPassage"/> in the scene file, in its order.</summary>
    public static readonly string[] PassageNames = ["integrated", "tabled"];

    /// <summary>Names of <see cref="AtlasCompositing"/> in the scene file, in its order.</summary>
    public static readonly string[] CompositingNames = ["perRay", "film"];

    private static (AtlasCompositing, int, int) Compositing(ObjectReader a)
    {
        var defaults = new AtlasDesc();
        AtlasCompositing mode = a.Get("compositing") is { } n && JsonValueReader.Choice(n, a.Diagnostics, "compositing mode", CompositingNames) is { } name
            ? (AtlasCompositing)Array.IndexOf(CompositingNames, name) : AtlasCompositing.PerRay;
        if (a.Get("filmSize") is not { } size) return (mode, defaults.FilmWidth, defaults.FilmHeight);
        if (mode != AtlasCompositing.Film)
            a.Error("filmSize", "\"filmSize\" sizes the far mouths' films, which only \"compositing\": \"film\" renders", "remove \"filmSize\", or add \"compositing\": \"film\"");
        if (size.Kind != JsonKind.Array || size.Items.Count != 2)
        {
            a.Error("filmSize", $"filmSize needs exactly 2 whole numbers [width, height] but is {size.Describe()}", "write e.g. [512, 256]");
            return (mode, defaults.FilmWidth, defaults.FilmHeight);
        }
        int? w = JsonValueReader.Integer(size.Items[0], a.Diagnostics, "filmSize width", 2, 16384);
        int? h = JsonValueReader.Integer(size.Items[1], a.Diagnostics, "filmSize height", 2, 16384);
        return (mode, w ?? defaults.FilmWidth, h ?? defaults.FilmHeight);
    }

    private static SceneDescription? Universe(JsonNode node, int index, SceneDiagnostics d, string baseDirectory, SceneLoadOptions options)
    {
        if (node.Kind != JsonKind.String)
        {
            d.Error(node, $"universe {index} must be a scene file name, but is {node.Describe()}", "write e.g. \"far-side.json\"");
            return null;
        }
        string resolved;
        try { resolved = Path.GetFullPath(Path.Combine(baseDirectory, node.Text)); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException)
        {
            d.Error(node, $"'{node.Text}' is not a usable path: {e.Message}", "write a relative or absolute file path");
            return null;
        }
        if (Files.ReferencePolicy.Violation(resolved, node.Text) is { } outside) { d.Error(node, outside, Files.ReferencePolicy.Fix); return null; }
        if (!File.Exists(resolved))
        {
            d.Error(node, $"universe {index}'s scene file '{resolved}' does not exist", "check the name; relative paths are resolved against this scene file's folder");
            return null;
        }
        _readingUniverse = true;
        try
        {
            (SceneDescription scene, IReadOnlyList<MeshInstanceRef> meshes) = SceneFileLoader.LoadWithMeshes(resolved, options);
            string? problem = scene.Metric is not null ? "a \"metric\"" : scene.Fields.Count > 0 ? "\"fields\""
                : scene.Camera != new CameraDesc() ? "a \"camera\" (only the root scene's camera is used)"
                : scene.Render != new RenderSettingsDesc() ? "\"render\" settings (only the root scene's apply)" : null;
            if (problem is not null)
            {
                d.Error(node, $"universe {index}'s scene file '{node.Text}' has {problem}, but the universes of an atlas are flat",
                    $"remove {problem} from '{node.Text}'");
                return null;
            }
            if (scene.Light.Points.Count > 0)
            {
                d.Error(node, $"universe {index}'s scene file '{node.Text}' has point lights (\"light.points\"), but an atlas's rays start only from the camera, so no shadow ray could start at its surfaces",
                    $"remove \"points\" from the light of '{node.Text}' and light it with its directional light");
                return null;
            }
            return SceneMeshes.Merge(scene, meshes);
        }
        catch (SceneFileException e)
        {
            d.Error(node, $"universe {index}'s scene file has errors:{Environment.NewLine}{e.Message}", "fix them in that file");
            return null;
        }
        finally { _readingUniverse = false; }
    }

    private static WormholeDesc? Wormhole(ObjectReader? w, int universes, string path)
    {
        if (w is null) return null;
        MouthDesc? a = Mouth(w.Object("a", "mouth", "mouth a"), universes, 0), b = Mouth(w.Object("b", "mouth", "mouth b"), universes, 1);
        if (!w.Has("a")) w.Diagnostics.Error(w.Node, "a wormhole needs mouth \"a\"", "add \"a\": { \"universe\": 0, \"position\": [0, 0, 0] }");
        if (!w.Has("b")) w.Diagnostics.Error(w.Node, "a wormhole needs mouth \"b\"", "add \"b\": { \"universe\": 1, \"position\": [0, 0, 0] }");
        return new WormholeDesc
        {
            Rho = w.Number("rho", NumberRule.Positive) ?? 1,
            HalfLength = w.Number("halfLength", NumberRule.NonNegative) ?? 0,
            FlareWidth = w.Number("flareWidth", NumberRule.Positive) ?? 1,
            A = a ?? new MouthDesc(),
            B = b ?? new MouthDesc { Universe = 1 },
            Path = path,
        };
    }

    private static MouthDesc? Mouth(ObjectReader? m, int universes, int defaultUniverse)
    {
        if (m is null) return null;
        int universe = m.Integer("universe", 0) ?? defaultUniverse;
        if (universe >= universes) m.Error("universe", $"universe {universe} does not exist: there are {universes} (0 … {universes - 1})", "use 0 (this scene) or the number of a listed universe");
        Double3 position = m.Vec3("position", example: "[0, 0, 0]") ?? Double3.Zero;
        Double3 rotation = m.Vec3("rotation", example: "[0, 90, 0]") ?? Double3.Zero;
        return new MouthDesc
        {
            Universe = universe,
            Placement = Affine3.FromTrs(position, rotation, Double3.One),
            Scale = m.Number("scale", NumberRule.Positive) ?? 1,
        };
    }
}
