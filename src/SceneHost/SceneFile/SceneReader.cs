using System.Collections.Generic;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads the root object: checks the format, then each section in an order that lets objects see materials.</summary>
internal static class SceneReader
{
    public static (SceneDescription? Scene, IReadOnlyList<MeshInstanceRef> MeshInstances) Read(JsonNode root, SceneDiagnostics d,
        string baseDirectory, SceneLoadOptions options)
    {
        if (root.Kind != JsonKind.Object)
        {
            d.Error(root, $"a scene must be a JSON object but this file holds {root.Describe()}",
                $"write {{ \"format\": \"{SceneFileLoader.SupportedFormat}\", … }}");
            return (null, []);
        }
        if (!FormatIsReadable(root, d)) return (null, []);

        ObjectReader s = ObjectReader.Open(root, "scene", "the scene", d)!;
        string name = s.String("name") ?? "scene";
        if (NameCheck.Problem(name) is { } badName) { s.Error("name", badName, NameCheck.Fix); name = "scene"; }
        CameraDesc camera = CameraReader.Read(s.Object("camera", "camera", "the camera"));
        IReadOnlyList<FieldSourceDesc> fields = FieldReader.ReadAll(s.Array("fields", "[ { \"rOuter\": 1 } ]"), d, options);
        var materials = SceneFileMaterials.Read(s.Get("materials"), d);
        CheckInteriorFields(materials, fields, d);
        var meshes = MeshLibrary.Read(s.Get("meshes"), d, baseDirectory, options);
        var meshInstances = new List<MeshInstanceRef>();
        IReadOnlyList<PrimitiveDesc> primitives = PrimitiveReader.ReadAll(s.Array("objects", "[ { \"type\": \"sphere\" } ]"), materials,
            meshes, meshInstances, d);
        LightDesc light = LightReader.Read(s.Object("light", "light", "the light"));
        BackgroundDesc background = BackgroundReader.Read(s.Get("background"), d, baseDirectory, options);
        RenderSettingsDesc render = RenderSettingsReader.Read(s.Object("render", "render", "the render settings"), metricScene: s.Has("metric"), atlasScene: s.Has(AtlasReader.Key));
        MetricDesc? metric = MetricReader.Read(s.Object("metric", "metric", "the metric"), node => BackgroundReader.Read(node, d, baseDirectory, options));
        AtlasDesc? atlas = AtlasReader.Read(s.Object(AtlasReader.Key, "atlas", "the atlas"), baseDirectory, options, s.Has("metric"), s.Has("fields"));

        return (new SceneDescription
        {
            Name = name, Camera = camera, Fields = fields, Primitives = primitives, Materials = materials.Materials,
            Light = light, Background = background, Render = render, Metric = metric, Atlas = atlas,
        }, meshInstances);
    }

    /// <summary>A dielectric's "interior" must name a field of the scene.</summary>
    private static void CheckInteriorFields(SceneFileMaterials materials, IReadOnlyList<FieldSourceDesc> fields, SceneDiagnostics d)
    {
        foreach ((int material, JsonNode node) in materials.InteriorReferences)
        {
            string path = materials.Materials[material].InteriorField!;
            bool found = false;
            foreach (FieldSourceDesc f in fields) found |= f.Path == path;
            if (found) continue;
            var names = new List<string>();
            foreach (FieldSourceDesc f in fields) names.Add(f.Path["fields/".Length..]);
            string? close = KeySuggester.Closest(node.Text, names);
            d.Error(node, $"no field is named '{node.Text}'",
                (close is null ? "" : $"did you mean '{close}'? ") + (names.Count == 0 ? "add the field under \"fields\" with \"name\": \"" + node.Text + "\""
                    : $"fields: {string.Join(", ", names)}"));
        }
    }

    /// <summary>False for another version of the format: its keys would mean other things, so nothing else is checked.</summary>
    private static bool FormatIsReadable(JsonNode root, SceneDiagnostics d)
    {
        const string Supported = SceneFileLoader.SupportedFormat;
        JsonMember? m = root.Find("format");
        if (m is null)
        {
            d.Error(root, "missing required key 'format'", $"add \"format\": \"{Supported}\" as the first key");
            return true;
        }
        JsonNode v = m.Value;
        if (v.Kind != JsonKind.String)
        {
            d.Error(v, $"'format' must be a string but is {v.Describe()}", $"write \"format\": \"{Supported}\"");
            return true;
        }
        if (v.Text == Supported) return true;
        if (v.Text.StartsWith("xprimeray-scene/", System.StringComparison.OrdinalIgnoreCase) &&
            !string.Equals(v.Text, Supported, System.StringComparison.OrdinalIgnoreCase))
        {
            d.Error(v, $"unsupported scene format '{v.Text}'",
                $"this version of xPRIMEray reads only \"{Supported}\"; convert the file or use a matching xPRIMEray");
            return false;
        }
        d.Error(v, $"'{v.Text}' is not a scene format this loader knows", $"write \"format\": \"{Supported}\" exactly");
        return true;
    }
}
