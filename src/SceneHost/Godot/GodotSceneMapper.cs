using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// The one mapping from a Godot node tree (<see cref="GodotNode"/>, live or read from a .tscn) to a
/// <see cref="SceneDescription"/>. Nodes are visited in ordinal order of their node path, so sibling order
/// in the editor never changes the snapshot, the material table or the warnings.
/// </summary>
public static class GodotSceneMapper
{
    /// <summary>Engine classes that only group or carry other nodes: silently walked through.</summary>
    private static readonly HashSet<string> Containers = new(StringComparer.Ordinal)
    {
        "Node", "Node3D", "Marker3D", "CanvasLayer", "Control", "StaticBody3D", "CollisionShape3D",
        "TextureRect", "Label", "Label3D", "Timer", "AnimationPlayer",
    };

    /// <summary>
    /// Maps <paramref name="root"/>; every node or resource that cannot be represented adds a warning naming it and is
    /// skipped or read with defaults. A scene that cannot be rendered as it stands (two metric nodes, a metric node that
    /// scales, contradictory metric parameters) throws, listing every such problem.
    /// </summary>
    /// <exception cref="GodotSceneException">The scene cannot be rendered; each error names its node.</exception>
    public static SceneDescription Map(GodotNode root, IList<string> warnings, string? sceneName = null)
    {
        var visits = new List<(string Path, GodotNode Node, Affine3 World)>();
        Collect(root, root.Name, null, visits);
        visits.Sort((a, b) => string.CompareOrdinal(a.Path, b.Path));
        var s = new Accumulator(warnings);
        foreach (var (path, node, world) in visits) Visit(s, path, node, world);
        return s.Finish(sceneName ?? root.Name);
    }

    private static void Collect(GodotNode node, string path, Affine3? parentWorld, List<(string, GodotNode, Affine3)> into)
    {
        // Godot hides a whole subtree under an invisible node.
        if (node.Get("visible") is false) return;
        Affine3? world = null;
        if (node.LocalTransform is { } local)
        {
            bool topLevel = node.Get("top_level") is true;
            world = parentWorld is { } pw && !topLevel ? pw.Compose(local) : local;
        }
        into.Add((path, node, world ?? Affine3.Identity));
        foreach (GodotNode child in node.Children) Collect(child, path + "/" + child.Name, world, into);
    }

    private static void Visit(Accumulator s, string path, GodotNode node, Affine3 world)
    {
        string owner = $"{path} ({node.Kind})";
        switch (node.Kind)
        {
            case AddonNames.FieldSource3D: s.Fields.Add(GodotAddonMapping.Field(node, "fields/" + path, world, owner, s.Warn)); break;
            case AddonNames.FieldGrid3D: s.GridResolution ??= GodotAddonMapping.GridResolution(node, owner, s.Warn); break;
            case AddonNames.MetricSource3D: s.Metrics.Add((owner, node, world)); break;
            case GodotWormholeMapping.Kind: s.Mouths.Add((owner, node, world)); break;
            case AddonNames.GrinFilmCamera: s.Cameras.Add((path, node, world, true)); break;
            case "Camera3D": s.Cameras.Add((path, node, world, false)); break;
            case "MeshInstance3D": Mesh(s, path, node, world, owner); break;
            case TscnInstance.Kind: InstancedScene(s, path, node, world, owner); break;
            case "DirectionalLight3D":
                if (s.Light is null) s.Light = GodotEnvironmentMapping.Light(node, world, owner, s.Warn);
                else s.Warn($"{owner}: only one DirectionalLight3D is rendered; this one is ignored");
                break;
            case "OmniLight3D": s.OmniLights.Add((owner, node, world)); break;
            case "WorldEnvironment":
                if (s.Background is null) s.Background = GodotEnvironmentMapping.Background(node, owner, s.Warn);
                else s.Warn($"{owner}: a second WorldEnvironment is ignored");
                break;
            default:
                if (AddonNames.DiagnosticNodes.Contains(node.Kind) || Containers.Contains(node.Type)) break;
                s.Warn($"{owner}: node type {node.Type} is not supported and is ignored");
                break;
        }
    }

    private static void Mesh(Accumulator s, string path, GodotNode node, Affine3 world, string owner)
    {
        if (node.Get("mesh") is not GodotResource mesh)
        {
            if (node.Get("mesh") is not null) s.Warn($"{owner}: mesh is not a mesh resource; skipped");
            return;
        }
        if (mesh.Type == "ArrayMesh")
        {
            s.Triangles.AddArrayMesh(path, node, mesh, world, owner, s.MaterialIndex, s.Warn);
            return;
        }
        if (GodotMeshMapping.Shape(mesh, owner, s.Warn) is not { } shape) return;
        s.Primitives.Add(new PrimitiveDesc
        {
            Path = "objects/" + path,
            Kind = shape.Kind,
            WorldFromLocal = world.Compose(shape.Shape),
            MaterialIndex = s.MaterialIndex(GodotMeshMapping.Material(node, mesh, owner, s.Warn)),
        });
    }

    /// <summary>A .tscn node that instances another scene: glTF files are imported and placed; other scenes are reported.</summary>
    private static void InstancedScene(Accumulator s, string path, GodotNode node, Affine3 world, string owner)
    {
        if (node.Get(TscnInstance.Property) is not GodotResource scene) return;
        string file = scene.Path ?? "";
        if (file.EndsWith(".glb", StringComparison.OrdinalIgnoreCase) || file.EndsWith(".gltf", StringComparison.OrdinalIgnoreCase))
            s.Triangles.AddGltfScene(path, scene, world, owner, s.MaterialIndex, s.Warn);
        else
            s.Warn($"{owner}: instanced scene {file} is not a .glb/.gltf file; only glTF scenes can be instanced, so it is skipped");
    }

    private sealed class Accumulator(IList<string> warnings)
    {
        public readonly GodotTriangleMeshes Triangles = new();
        public readonly List<FieldSourceDesc> Fields = new();
        public readonly List<PrimitiveDesc> Primitives = new();
        public readonly List<MaterialDesc> Materials = new() { new MaterialDesc() };
        public readonly List<(string Path, GodotNode Node, Affine3 World, bool Film)> Cameras = new();
        public readonly List<(string Owner, GodotNode Node, Affine3 World)> Metrics = new();
        public readonly List<(string Owner, GodotNode Node, Affine3 World)> Mouths = new();
        public readonly List<(string Owner, GodotNode Node, Affine3 World)> OmniLights = new();
        public readonly List<GodotSceneError> Errors = new();
        public LightDesc? Light;
        public BackgroundDesc? Background;
        public int? GridResolution;

        public void Warn(string message) => warnings.Add(message);

        public int MaterialIndex(MaterialDesc m)
        {
            int i = Materials.IndexOf(m);
            if (i >= 0) return i;
            Materials.Add(m);
            return Materials.Count - 1;
        }

        public SceneDescription Finish(string name)
        {
            var (camera, render) = GodotAddonMapping.CameraAndSettings(Cameras, Warn);
            if (GridResolution is { } res) render = render with { UseFieldGrid = true, FieldGridResolution = res };
            MetricDesc? metric = Metric();
            AtlasDesc? atlas = GodotWormholeMapping.Atlas(Mouths, Warn, (owner, line, problem, fix) => Errors.Add(new GodotSceneError(owner, line, problem, fix)));
            if (atlas is not null && metric is not null)
                Errors.Add(new GodotSceneError(Mouths[0].Owner, Mouths[0].Node.Line, "a scene with WormholeMouth3D nodes cannot also have a MetricSource3D: its light is curved only inside the mouths", "remove the MetricSource3D (or the mouths)"));
            if (atlas is not null && Fields.Count > 0)
                Errors.Add(new GodotSceneError(Mouths[0].Owner, Mouths[0].Node.Line, "a scene with WormholeMouth3D nodes cannot have FieldSource3D nodes: light between the mouths travels in straight lines", "remove the FieldSource3D nodes (or the mouths)"));
            if (Errors.Count > 0) throw new GodotSceneException(Errors.ToArray());
            return new SceneDescription
            {
                Name = name,
                Camera = camera,
                Fields = Fields.ToArray(),
                Primitives = Primitives.ToArray(),
                Meshes = Triangles.Meshes.ToArray(),
                MeshInstances = Triangles.Instances.ToArray(),
                Materials = Materials.ToArray(),
                Light = GodotEnvironmentMapping.WithOmniLights(Light, OmniLights, NoPointLightsBecause(metric, atlas, render), Warn),
                Background = Background ?? new BackgroundDesc(),
                Render = render,
                Metric = metric,
                Atlas = atlas,
            };
        }

        /// <summary>
        /// Why this scene cannot have point lights (the core refuses them where no shadow ray starts at a surface), or
        /// null: OmniLight3Ds there are warned about and skipped, since a Godot scene keeps its lights for the engine's view.
        /// </summary>
        private static string? NoPointLightsBecause(MetricDesc? metric, AtlasDesc? atlas, RenderSettingsDesc render) =>
            metric is not null ? "the scene has a MetricSource3D, whose rays start only from the camera"
            : atlas is not null || GodotWormholeMapping.ReadingFarScene ? "a wormhole scene's rays start only from the camera"
            : render.Transport == TransportMode.AnalyticBend ? "the AnalyticBend transport bends rays relative to the camera only"
            : render.TransportModel == TransportModel.GordonGeodesic ? "the Gordon transport model launches rays from the camera only"
            : null;

        /// <summary>The one metric node's metric (fields and geometry are kept beside it: the core decides how they combine).</summary>
        private MetricDesc? Metric()
        {
            if (Metrics.Count == 0) return null;
            if (Metrics.Count > 1)
            {
                string all = string.Join(", ", Metrics.Select(m => m.Owner));
                foreach (var (owner, node, _) in Metrics.Skip(1))
                    Errors.Add(new GodotSceneError(owner, node.Line, $"a scene has at most one metric, but this one has {Metrics.Count} MetricSource3D nodes: {all}",
                        "delete or hide all but one"));
                return null;
            }
            var (who, metricNode, world) = Metrics[0];
            return GodotMetricMapping.Metric(metricNode, world, who, Warn, (problem, fix) => Errors.Add(new GodotSceneError(who, metricNode.Line, problem, fix)));
        }
    }
}
