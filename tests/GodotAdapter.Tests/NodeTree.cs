using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Godot;

namespace XPrimeRay.GodotAdapter.Tests;

/// <summary>Hand-built node trees: the plain model the live reader and the .tscn reader both produce.</summary>
internal static class NodeTree
{
    public static GodotNode Node(string name, string type, Affine3? local = null, string? script = null,
        Dictionary<string, object?>? props = null, params GodotNode[] children) =>
        new(name, type, script, local ?? (type.EndsWith("3D") ? Affine3.Identity : null), props ?? new Dictionary<string, object?>(), children);

    public static Dictionary<string, object?> Props(params (string Key, object? Value)[] kv) => kv.ToDictionary(p => p.Key, p => p.Value);

    public static GodotResource Res(string type, params (string Key, object? Value)[] kv) => new(type, Props(kv), type + "_1");

    public static GodotNode Mesh(string name, GodotResource mesh, Affine3? local = null) =>
        Node(name, "MeshInstance3D", local, props: Props(("mesh", mesh)));
}
