using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Reads the "objects" array: each entry's "type" picks its keys and how it maps to a unit primitive;
/// "mesh" entries become <see cref="MeshInstanceRef"/>s instead.
/// </summary>
internal static class PrimitiveReader
{
    private static readonly PrimitiveKind[] Kinds = [PrimitiveKind.Sphere, PrimitiveKind.Box, PrimitiveKind.Plane, PrimitiveKind.Disk];

    private const string MeshType = "mesh";

    public static IReadOnlyList<PrimitiveDesc> ReadAll(IReadOnlyList<JsonNode>? items, SceneFileMaterials materials, MeshLibrary meshes,
        List<MeshInstanceRef> meshInstances, SceneDiagnostics d)
    {
        var primitives = new List<PrimitiveDesc>();
        var paths = new Dictionary<string, JsonNode>(StringComparer.Ordinal);
        for (int i = 0; i < (items?.Count ?? 0); i++)
        {
            JsonNode item = items![i];
            if (item.Kind != JsonKind.Object)
            {
                JsonValueReader.TypeError<int>(item, d, "an object", "write { \"type\": \"sphere\", \"radius\": 1 }");
                continue;
            }
            if (IsMesh(item))
            {
                ObjectReader m = ObjectReader.Open(item, MeshType, "a 'mesh' object", d)!;
                if (ReadMesh(m, EntityPath.Of(m, "objects", i, paths), materials, meshes) is { } instance) meshInstances.Add(instance);
                continue;
            }
            if (Kind(item, d) is not { } kind) continue;
            string table = kind.ToString().ToLowerInvariant();
            ObjectReader o = ObjectReader.Open(item, table, $"a '{table}' object", d)!;
            string path = EntityPath.Of(o, "objects", i, paths);
            if (Read(o, kind) is not { } placed) continue;
            primitives.Add(new PrimitiveDesc
            {
                Path = path,
                Kind = kind,
                WorldFromLocal = placed.WorldFromLocal,
                InnerRadius = placed.InnerRadius,
                MaterialIndex = materials.Resolve(o.Get("material"), path),
            });
        }
        return primitives;
    }

    private static bool IsMesh(JsonNode item) =>
        item.Find("type")?.Value is { Kind: JsonKind.String } type && string.Equals(type.Text, MeshType, StringComparison.OrdinalIgnoreCase);

    private static PrimitiveKind? Kind(JsonNode item, SceneDiagnostics d)
    {
        if (item.Find("type")?.Value is not { } type)
        {
            d.Error(item, "the object has no 'type'", "add \"type\": one of sphere, box, plane, disk, mesh");
            return null;
        }
        if (type.Kind == JsonKind.String && !Array.Exists(Kinds, k => string.Equals(k.ToString(), type.Text, StringComparison.OrdinalIgnoreCase)))
        {
            string[] names = ["sphere", "box", "plane", "disk", MeshType];
            string? close = KeySuggester.Closest(type.Text, names);
            d.Error(type, $"unknown object type '{type.Text}'", (close is null ? "" : $"did you mean '{close}'? ") + $"allowed values: {string.Join(", ", names)}");
            return null;
        }
        return JsonValueReader.Enum(type, d, "object type", Kinds, lowerCase: true);
    }

    private static MeshInstanceRef? ReadMesh(ObjectReader o, string path, SceneFileMaterials materials, MeshLibrary meshes)
    {
        Affine3 worldFromLocal = TransformReader.Read(o.Object("transform", "transform", "the mesh transform"));
        int? material = o.Has("material") ? materials.Resolve(o.Get("material"), path) : null;
        if (o.Get("mesh") is not { } reference)
        {
            o.Error("mesh", "a 'mesh' object needs 'mesh': the name of an entry under \"meshes\"",
                "add \"mesh\": \"teapot\" and define \"meshes\": { \"teapot\": { \"file\": \"models/teapot.glb\" } }");
            return null;
        }
        if (meshes.Resolve(reference, o.Diagnostics) is not { } found) return null;
        return new MeshInstanceRef(path, reference.Text, found.File, found.Scene, worldFromLocal, material);
    }

    private static (Affine3 WorldFromLocal, double InnerRadius)? Read(ObjectReader o, PrimitiveKind kind)
    {
        switch (kind)
        {
            case PrimitiveKind.Sphere:
            {
                Double3 center = o.Vec3("center", example: "[0, 1, 0]") ?? Double3.Zero;
                double radius = o.Number("radius", NumberRule.Positive) ?? 1;
                return (Affine3.FromTrs(center, Double3.Zero, new Double3(radius, radius, radius)), 0);
            }
            case PrimitiveKind.Box:
            {
                Double3 center = o.Vec3("center", example: "[0, 0.5, 0]") ?? Double3.Zero;
                Double3 size = o.Vec3("size", NumberRule.Positive, "[1, 1, 1]") ?? Double3.One;
                Double3 rotation = o.Vec3("rotation", example: "[0, 45, 0]") ?? Double3.Zero;
                return (Affine3.FromTrs(center, rotation, size), 0);
            }
            case PrimitiveKind.Plane:
            {
                Double3 point = o.Vec3("point", example: "[0, 0, 0]") ?? Double3.Zero;
                Double3 normal = o.Direction("normal", "[0, 1, 0]") ?? Double3.UnitY;
                return (NormalFrame.FromNormal(point, normal, 1), 0);
            }
            default:
            {
                Double3 center = o.Vec3("center", example: "[0, 0, 0]") ?? Double3.Zero;
                Double3 normal = o.Direction("normal", "[0, 1, 0]") ?? Double3.UnitY;
                double? radiusRead = o.Number("radius", NumberRule.Positive), innerRead = o.Number("innerRadius", NumberRule.NonNegative);
                double radius = radiusRead ?? 1, inner = innerRead ?? 0;
                if (inner >= radius && ObjectReader.Usable(o, "radius", radiusRead) && ObjectReader.Usable(o, "innerRadius", innerRead))
                    o.Error("innerRadius", $"innerRadius ({inner}) must be smaller than radius ({radius})",
                        "a disk with a hole needs innerRadius < radius; use 0 for a full disk");
                return (NormalFrame.FromNormal(center, normal, radius), inner / radius);
            }
        }
    }
}
