using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Engine-free snapshot of one Godot node: what both front doors (the live SceneTree and the .tscn reader)
/// produce and <see cref="GodotSceneMapper"/> consumes. Property names and value shapes follow Godot's own
/// (snake_case for engine properties, the C# member name for the addon's exports); see <see cref="GodotValues"/>.
/// </summary>
/// <param name="Name">The node's name (unique among its siblings).</param>
/// <param name="Type">Engine class, e.g. "MeshInstance3D".</param>
/// <param name="Script">Class of the attached C# script ("FieldSource3D"), or null.</param>
/// <param name="LocalTransform">Transform relative to the parent; null for nodes that are not Node3D.</param>
/// <param name="Properties">Stored properties (a .tscn holds only those that differ from the default).</param>
/// <param name="Children">Child nodes in tree order.</param>
/// <param name="Line">Line of the node's header in a .tscn (0 for live nodes), for messages.</param>
public sealed record GodotNode(
    string Name,
    string Type,
    string? Script,
    Affine3? LocalTransform,
    IReadOnlyDictionary<string, object?> Properties,
    IReadOnlyList<GodotNode> Children,
    int Line = 0)
{
    /// <summary>The script class when present, else the engine class: what the mapper dispatches on.</summary>
    public string Kind => Script ?? Type;

    /// <summary>The value of <paramref name="name"/>, or null when it is not stored.</summary>
    public object? Get(string name) => Properties.TryGetValue(name, out object? v) ? v : null;
}

/// <summary>
/// A resource (mesh, material, environment) as plain data. <see cref="Id"/> names a scene-local resource;
/// <see cref="Path"/> is set for external ones (a file such as "res://models/ship.glb") and
/// <see cref="ResolvedPath"/> is that file on disk when known.
/// </summary>
public sealed record GodotResource(string Type, IReadOnlyDictionary<string, object?> Properties, string? Id = null, string? Path = null, string? ResolvedPath = null)
{
    public object? Get(string name) => Properties.TryGetValue(name, out object? v) ? v : null;
}

/// <summary>Godot's Color: components as stored (sRGB-encoded for albedo, light and background colours).</summary>
public readonly record struct GodotColor(double R, double G, double B, double A = 1);

/// <summary>Godot's Vector2.</summary>
public readonly record struct GodotVector2(double X, double Y);

/// <summary>A NodePath value.</summary>
public readonly record struct GodotNodePath(string Path);

/// <summary>A constructor the reader keeps but does not interpret, e.g. <c>PackedVector3Array(...)</c>.</summary>
public sealed record GodotCall(string Name, IReadOnlyList<object?> Arguments);
