using System.Collections.Generic;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.RendererCore.Snapshot;
using XPrimeRay.SceneHost.Godot;
using CoreSnapshotBuilder = XPrimeRay.RendererCore.Snapshot.SnapshotBuilder;

namespace XPrimeRay.GodotAdapter;

/// <summary>
/// The Godot front door of the snapshot builder (charter §2, §4 GodotAdapter/SnapshotBuilder): a node tree
/// → <see cref="SceneDescription"/> through <see cref="GodotSceneMapper"/> (the mapping the .tscn reader
/// uses too) → the core <see cref="CoreSnapshotBuilder"/> that the headless host uses. One code path, two
/// front doors; the tree is walked in ordinal node-path order.
/// </summary>
public static class GodotSnapshotBuilder
{
    /// <summary>The scene description of <paramref name="root"/>; unsupported nodes and resources are named in <paramref name="warnings"/>.</summary>
    /// <exception cref="GodotSceneException">The scene cannot be rendered as it stands (e.g. two MetricSource3D nodes, one that scales).</exception>
    public static SceneDescription DescribeGodotScene(GodotNode root, out IReadOnlyList<string> warnings, string? sceneName = null)
    {
        var list = new List<string>();
        SceneDescription scene = GodotSceneMapper.Map(root, list, sceneName);
        warnings = list;
        return scene;
    }

    /// <summary>Builds the immutable snapshot of <paramref name="root"/>.</summary>
    /// <exception cref="SnapshotBuildException">An entity is invalid (e.g. rInner ≥ rOuter, a zero scale).</exception>
    /// <exception cref="GodotSceneException">The scene cannot be mapped (see <see cref="DescribeGodotScene"/>).</exception>
    public static SceneSnapshot BuildFromGodotScene(GodotNode root, out IReadOnlyList<string> warnings, string? sceneName = null) =>
        CoreSnapshotBuilder.Build(DescribeGodotScene(root, out warnings, sceneName));

    /// <summary>Builds the snapshot of a live scene tree (reads it with <see cref="LiveSceneReader"/>; main thread only).</summary>
    public static SceneSnapshot BuildFromGodotScene(global::Godot.Node root, out IReadOnlyList<string> warnings) =>
        BuildFromGodotScene(LiveSceneReader.Read(root), out warnings, root.Name);
}
