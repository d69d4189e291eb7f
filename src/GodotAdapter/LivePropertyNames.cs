using System;
using System.Collections.Generic;
using System.Linq;
using System.Reflection;
using XPrimeRay.SceneHost.Godot;

namespace XPrimeRay.GodotAdapter;

/// <summary>
/// The properties <see cref="GodotSceneMapper"/> reads, per engine class or addon node: what the live reader
/// asks each node and resource for, so the live tree carries the same names a .tscn stores.
/// </summary>
public static class LivePropertyNames
{
    private static readonly string[] Spatial = ["visible", "top_level"];

    private static readonly Dictionary<string, string[]> Nodes = new(StringComparer.Ordinal)
    {
        ["MeshInstance3D"] = ["mesh", "material_override", "surface_material_override/0"],
        ["Camera3D"] = ["fov", "size", "projection", "keep_aspect", "current"],
        ["DirectionalLight3D"] = ["light_color", "light_energy"],
        ["OmniLight3D"] = ["light_color", "light_energy", "omni_range", "omni_attenuation"],
        ["WorldEnvironment"] = ["environment"],
        [AddonNames.FieldSource3D] = Constants(typeof(AddonNames.Field)),
        [AddonNames.FieldGrid3D] = Constants(typeof(AddonNames.Grid)),
        [AddonNames.MetricSource3D] = [.. AddonNames.Metric.All],
        [GodotWormholeMapping.Kind] = [.. GodotWormholeMapping.All],
        [AddonNames.GrinFilmCamera] = [.. Constants(typeof(AddonNames.Camera)), "fov", "size", "projection", "keep_aspect", "current"],
    };

    private static readonly Dictionary<string, string[]> Resources = new(StringComparer.Ordinal)
    {
        ["SphereMesh"] = ["radius", "height", "is_hemisphere", "material"],
        ["BoxMesh"] = ["size", "material"],
        ["PlaneMesh"] = ["size", "orientation", "center_offset", "material"],
        // ArrayMesh surfaces are read through Mesh.SurfaceGetArrays, not as properties (LiveSceneReader).
        ["StandardMaterial3D"] = ["albedo_color", "albedo_texture", "emission_enabled", "emission", "emission_energy_multiplier", .. GodotMaterialKinds.Properties],
        ["ORMMaterial3D"] = ["albedo_color", "albedo_texture", "emission_enabled", "emission", "emission_energy_multiplier", .. GodotMaterialKinds.Properties],
        ["Environment"] = ["background_mode", "background_color", "background_energy_multiplier", "sky", "sky_rotation"],
        ["Sky"] = ["sky_material"],
        ["PanoramaSkyMaterial"] = ["panorama", "energy_multiplier"],
    };

    /// <summary>Names to read from a node of engine class <paramref name="type"/> with script class <paramref name="script"/>.</summary>
    public static IEnumerable<string> ForNode(string type, string? script, bool spatial)
    {
        IEnumerable<string> names = spatial ? Spatial : [];
        if (Nodes.TryGetValue(type, out string[]? byType)) names = names.Concat(byType);
        if (script is not null && Nodes.TryGetValue(script, out string[]? byScript)) names = names.Concat(byScript);
        return names.Distinct(StringComparer.Ordinal);
    }

    /// <summary>Names to read from a resource of class <paramref name="type"/>.</summary>
    public static IReadOnlyList<string> ForResource(string type) => Resources.TryGetValue(type, out string[]? n) ? n : [];

    private static string[] Constants(Type holder) =>
        holder.GetFields(BindingFlags.Public | BindingFlags.Static).Where(f => f.IsLiteral).Select(f => (string)f.GetRawConstantValue()!).ToArray();
}
