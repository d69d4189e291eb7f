using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Reads the "objects" array: each entry's "type" picks its keys and how it maps to a unit primitive.</summary>
internal static class PrimitiveReader
{
    private static readonly PrimitiveKind[] Kinds = [PrimitiveKind.Sphere, PrimitiveKind.Box, PrimitiveKind.Plane, PrimitiveKind.Disk];

    public static IReadOnlyList<PrimitiveDesc> ReadAll(IReadOnlyList<JsonNode>? items, MaterialTable materials, SceneDiagnostics d)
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

    private static PrimitiveKind? Kind(JsonNode item, SceneDiagnostics d)
    {
        if (item.Find("type")?.Value is { } type) return JsonValueReader.Enum(type, d, "object type", Kinds, lowerCase: true);
        d.Error(item, "the object has no 'type'", "add \"type\": one of sphere, box, plane, disk");
        return null;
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
