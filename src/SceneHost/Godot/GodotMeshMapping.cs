using System;
using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// MeshInstance3D → analytic primitives. SphereMesh, BoxMesh and PlaneMesh map exactly (a PlaneMesh is a
/// finite quad, so it becomes a box one thousandth of its size thick rather than the infinite plane primitive);
/// ArrayMesh goes to <see cref="GodotTriangleMeshes"/>; other meshes are reported.
/// </summary>
internal static class GodotMeshMapping
{
    /// <summary>Thickness of a PlaneMesh's box relative to its larger side: thin enough to look flat, thick enough to invert.</summary>
    private const double PlaneThickness = 1e-3;

    /// <summary>Local-from-primitive transform of a mesh resource, or null (reported) when it has no analytic form.</summary>
    public static (PrimitiveKind Kind, Affine3 Shape)? Shape(GodotResource mesh, string owner, Action<string> warn)
    {
        var p = mesh.Properties;
        string who = $"{owner} ({mesh.Type})";
        switch (mesh.Type)
        {
            case "SphereMesh":
            {
                double r = GodotValues.Number(p, "radius", 0.5, who, warn);
                double h = GodotValues.Number(p, "height", 1.0, who, warn);
                if (GodotValues.Flag(p, "is_hemisphere", false, who, warn))
                    warn($"{who}: is_hemisphere is not supported; rendering the whole sphere");
                // Godot squashes the sphere to its height: an ellipsoid with semi-axes r, h/2, r.
                return (PrimitiveKind.Sphere, Scale(r, h / 2, r));
            }
            case "BoxMesh":
            {
                Double3 s = GodotValues.Vector(p, "size", new Double3(1, 1, 1), who, warn);
                return (PrimitiveKind.Box, Scale(s.X, s.Y, s.Z));
            }
            case "PlaneMesh":
            {
                GodotVector2 s = GodotValues.Vector2(p, "size", new GodotVector2(2, 2), who, warn);
                int orientation = GodotValues.Integer(p, "orientation", 1, who, warn);
                Double3 offset = GodotValues.Vector(p, "center_offset", default, who, warn);
                double t = PlaneThickness * Math.Max(Math.Abs(s.X), Math.Abs(s.Y));
                // PlaneMesh orientations: 0 faces +X (size is Z×Y), 1 faces +Y (X×Z), 2 faces +Z (X×Y).
                Affine3 box = orientation switch
                {
                    0 => Scale(t, s.Y, s.X),
                    2 => Scale(s.X, s.Y, t),
                    _ => Scale(s.X, t, s.Y),
                };
                if (orientation is < 0 or > 2) warn($"{who}: orientation {orientation} is unknown; using FACE_Y");
                return (PrimitiveKind.Box, Affine3.Translation(offset).Compose(box));
            }
            default:
                warn($"{who}: mesh type {mesh.Type} is not supported (SphereMesh, BoxMesh, PlaneMesh and ArrayMesh are); the mesh is skipped");
                return null;
        }
    }

    /// <summary>The material of a primitive mesh (surface 0): see <see cref="Material(GodotNode, int, GodotResource?, string, Action{string})"/>.</summary>
    public static MaterialDesc Material(GodotNode node, GodotResource mesh, string owner, Action<string> warn) =>
        Material(node, 0, mesh.Get("material") as GodotResource, owner, warn);

    /// <summary>Surface <paramref name="surface"/>'s material: material_override, then surface_material_override/&lt;surface&gt;, then the mesh's own.</summary>
    public static MaterialDesc Material(GodotNode node, int surface, GodotResource? own, string owner, Action<string> warn)
    {
        object? m = node.Get("material_override") ?? node.Get($"surface_material_override/{surface}") ?? own;
        if (m is not GodotResource material) return new MaterialDesc();
        string who = $"{owner} ({material.Type})";
        if (material.Type is not ("StandardMaterial3D" or "ORMMaterial3D"))
        {
            warn($"{who}: only StandardMaterial3D colours are read; using the default material");
            return new MaterialDesc();
        }
        var p = material.Properties;
        Double3 albedo = GodotColorSpace.ToLinear(GodotValues.Color(p, "albedo_color", new GodotColor(1, 1, 1), who, warn));
        Double3 emission = default;
        bool emissive = GodotValues.Flag(p, "emission_enabled", false, who, warn);
        if (emissive)
            emission = GodotColorSpace.ToLinear(GodotValues.Color(p, "emission", new GodotColor(0, 0, 0), who, warn))
                       * GodotValues.Number(p, "emission_energy_multiplier", 1, who, warn);
        if (p.ContainsKey("albedo_texture")) warn($"{who}: albedo_texture is not supported; using albedo_color");
        // The kind: explicit metadata, else read off metallic/roughness/emission (GodotMaterialKinds).
        return GodotMaterialKinds.Apply(new MaterialDesc { Name = material.Id ?? material.Path ?? owner, BaseColor = albedo, Emission = emission },
            p, emissive, who, warn);
    }

    private static Affine3 Scale(double x, double y, double z) => new(x, 0, 0, 0, y, 0, 0, 0, z, default);
}
