using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// The scene's materials by index: 0 is "default" (replaceable by a material named "default"), then the
/// named "materials" in file order, then inline materials of objects in object order.
/// </summary>
internal sealed class SceneFileMaterials
{
    public const string DefaultName = "default";
    private readonly List<MaterialDesc> _materials = [new MaterialDesc()];
    private readonly Dictionary<string, int> _byName = new(StringComparer.Ordinal) { [DefaultName] = 0 };
    private readonly SceneDiagnostics _d;

    private SceneFileMaterials(SceneDiagnostics d) { _d = d; }

    public IReadOnlyList<MaterialDesc> Materials => _materials;

    /// <summary>Each material's "interior" value, so the scene reader can check that the named field exists.</summary>
    public IReadOnlyList<(int Material, JsonNode Node)> InteriorReferences => _interiors;
    private readonly List<(int, JsonNode)> _interiors = [];

    public static SceneFileMaterials Read(JsonNode? map, SceneDiagnostics d)
    {
        var table = new SceneFileMaterials(d);
        if (map is null) return table;
        if (map.Kind != JsonKind.Object)
        {
            JsonValueReader.TypeErrorRef<SceneFileMaterials>(map, d, "an object mapping material names to materials",
                "write { \"red\": { \"baseColor\": [0.8, 0.1, 0.1] } }");
            return table;
        }
        foreach (JsonMember m in map.Members)
        {
            if (m.Key.Trim().Length == 0)
            {
                d.Error(m.Line, m.Column, m.Path, "a material name is empty", "give the material a non-empty name");
                continue;
            }
            if (NameCheck.Problem(m.Key) is { } badName)
            {
                d.Error(m.Line, m.Column, m.Path, badName, NameCheck.Fix);
                continue;
            }
            MaterialDesc material = ReadMaterial(ObjectReader.Open(m.Value, "material", $"material '{m.Key}'", d), m.Key, out JsonNode? interior);
            int index = m.Key == DefaultName ? 0 : table._materials.Count;
            if (m.Key == DefaultName) table._materials[0] = material;
            else { table._byName[m.Key] = index; table._materials.Add(material); }
            if (interior is not null) table._interiors.Add((index, interior));
        }
        return table;
    }

    /// <summary>Index for an object's "material": a name, an inline material object, or absent (0).</summary>
    public int Resolve(JsonNode? reference, string ownerPath)
    {
        if (reference is null) return 0;
        if (reference.Kind == JsonKind.String)
        {
            if (_byName.TryGetValue(reference.Text, out int index)) return index;
            string? close = KeySuggester.Closest(reference.Text, _byName.Keys);
            _d.Error(reference, $"unknown material '{reference.Text}'",
                (close is null ? "" : $"did you mean '{close}'? ") + $"known materials: {string.Join(", ", _byName.Keys.OrderBy(k => _byName[k]))}" +
                "; define it under \"materials\" or write the material inline as an object");
            return 0;
        }
        if (reference.Kind == JsonKind.Object)
        {
            _materials.Add(ReadMaterial(ObjectReader.Open(reference, "material", "an inline material", _d), ownerPath + "/material", out JsonNode? interior));
            if (interior is not null) _interiors.Add((_materials.Count - 1, interior));
            return _materials.Count - 1;
        }
        JsonValueReader.TypeError<int>(reference, _d, "a material name or a material object",
            "write \"material\": \"checker\" or \"material\": { \"baseColor\": [0.8, 0.2, 0.2] }");
        return 0;
    }

    private static readonly MaterialKind[] Kinds = [MaterialKind.Diffuse, MaterialKind.Mirror, MaterialKind.Dielectric, MaterialKind.Emissive];

    /// <summary>The keys each kind reads besides "type"; any other is an error (it would be ignored).</summary>
    private static string[] KeysOf(MaterialKind kind) => kind switch
    {
        MaterialKind.Mirror => ["baseColor"],
        MaterialKind.Dielectric => ["ior", "interior"],
        MaterialKind.Emissive => ["emission"],
        _ => ["baseColor", "emission", "checker"],
    };

    private static MaterialDesc ReadMaterial(ObjectReader? m, string name, out JsonNode? interiorNode)
    {
        var defaults = new MaterialDesc();
        interiorNode = null;
        if (m is null) return new MaterialDesc { Name = name };
        MaterialKind kind = m.Enum("type", "material type", Kinds, lowerCase: true) ?? MaterialKind.Diffuse;
        string[] applies = KeysOf(kind);
        foreach (string key in new[] { "baseColor", "emission", "checker", "ior", "interior" })
            if (m.Has(key) && Array.IndexOf(applies, key) < 0)
                m.ErrorAtKey(key, $"\"{key}\" does not apply to a {kind.ToString().ToLowerInvariant()} material",
                    $"remove it (a {kind.ToString().ToLowerInvariant()} material reads {string.Join(", ", applies.Select(k => "\"" + k + "\""))})");
        string? interior = kind == MaterialKind.Dielectric ? m.String("interior") : null;
        if (interior is not null)
        {
            interiorNode = m.Get("interior");
            if (m.Has("ior"))
                m.ErrorAtKey("ior", "\"ior\" and \"interior\" both give the glass's index",
                    "remove \"ior\": with a field inside, the index at each point is the field's n");
        }
        ObjectReader? checker = m.Object("checker", "checker", "the checker pattern");
        Double3? checkerColor = checker is null ? null : checker.Color("color") ?? new Double3(0.1, 0.1, 0.1);
        return new MaterialDesc
        {
            Name = name,
            Kind = kind,
            Ior = m.Number("ior", NumberRule.Positive) ?? MaterialDesc.DefaultIor,
            InteriorField = interior is null ? null : "fields/" + interior,
            BaseColor = m.Color("baseColor") ?? defaults.BaseColor,
            Emission = m.Color("emission") ?? defaults.Emission,
            CheckerColor = checkerColor,
            CheckerScale = checker?.Number("scale", NumberRule.Positive) ?? defaults.CheckerScale,
        };
    }
}
