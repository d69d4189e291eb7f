using System;
using System.Collections.Generic;
using System.IO;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Meshes;

namespace XPrimeRay.SceneHost.Godot;

/// <summary>
/// Triangle meshes of a Godot tree → <see cref="MeshDesc"/> and <see cref="MeshInstanceDesc"/>: ArrayMesh surfaces
/// (live, or decoded from a .tscn) and instanced glTF scenes (imported with <see cref="MeshImporter"/>). Each distinct
/// mesh resource (by reference) or file is converted once and shared by all its instances. A node that places one
/// mesh keeps its entity path <c>objects/&lt;node path&gt;</c>; one that places several (surfaces, glTF parts) gets
/// <c>objects/&lt;node path&gt;/0</c>, <c>/1</c>, … in surface (or file instance) order.
/// </summary>
internal sealed class GodotTriangleMeshes
{
    private readonly List<MeshDesc> _meshes = new();
    private readonly List<MeshInstanceDesc> _instances = new();
    private readonly Dictionary<GodotResource, List<(int Mesh, GodotResource? Material)>> _arrayMeshes = new(ReferenceEqualityComparer.Instance);
    private readonly Dictionary<string, (ImportedScene Scene, int[] MeshIndex)?> _files = new(StringComparer.Ordinal);
    private readonly Dictionary<(string File, int Material), MaterialDesc> _fileMaterials = new();

    public IReadOnlyList<MeshDesc> Meshes => _meshes;
    public IReadOnlyList<MeshInstanceDesc> Instances => _instances;

    /// <summary>Places every triangle surface of the ArrayMesh <paramref name="mesh"/> at <paramref name="world"/>.</summary>
    public void AddArrayMesh(string path, GodotNode node, GodotResource mesh, Affine3 world, string owner, Func<MaterialDesc, int> materialIndex, Action<string> warn)
    {
        if (!_arrayMeshes.TryGetValue(mesh, out var surfaces))
        {
            surfaces = Convert(mesh, $"{owner} (ArrayMesh)", warn);
            _arrayMeshes[mesh] = surfaces;
        }
        for (int k = 0; k < surfaces.Count; k++)
        {
            MaterialDesc material = GodotMeshMapping.Material(node, k, surfaces[k].Material, owner, warn);
            _instances.Add(new MeshInstanceDesc
            {
                Path = surfaces.Count == 1 ? "objects/" + path : $"objects/{path}/{k}",
                MeshIndex = surfaces[k].Mesh,
                WorldFromLocal = world,
                MaterialIndex = materialIndex(material),
            });
        }
    }

    /// <summary>
    /// Places the glTF scene <paramref name="scene"/> (an instanced .glb/.gltf) at <paramref name="world"/>, the
    /// instancing node's world transform; the file's own node transforms are composed after it.
    /// </summary>
    public void AddGltfScene(string path, GodotResource scene, Affine3 world, string owner, Func<MaterialDesc, int> materialIndex, Action<string> warn)
    {
        string file = scene.ResolvedPath ?? scene.Path ?? "";
        if (!_files.TryGetValue(file, out var imported))
        {
            imported = Import(file, scene.Path ?? file, owner, warn);
            _files[file] = imported;
        }
        if (imported is not var (s, meshIndex)) return;
        for (int k = 0; k < s.Instances.Count; k++)
        {
            ImportedInstance instance = s.Instances[k];
            ImportedMesh mesh = s.Meshes[instance.MeshIndex];
            int material = 0;
            if (mesh.MaterialIndex >= 0)
            {
                if (!_fileMaterials.TryGetValue((file, mesh.MaterialIndex), out MaterialDesc? m))
                    _fileMaterials[(file, mesh.MaterialIndex)] = m = ToMaterial(s.Materials[mesh.MaterialIndex], Path.GetFileName(file));
                material = materialIndex(m);
            }
            _instances.Add(new MeshInstanceDesc
            {
                Path = s.Instances.Count == 1 ? "objects/" + path : $"objects/{path}/{k}",
                MeshIndex = meshIndex[instance.MeshIndex],
                WorldFromLocal = world.Compose(instance.WorldFromLocal),
                MaterialIndex = material,
            });
        }
    }

    private (ImportedScene, int[])? Import(string file, string shownAs, string owner, Action<string> warn)
    {
        ImportedScene s;
        try { s = MeshImporter.Import(file); }
        catch (MeshImportException e)
        {
            warn($"{owner}: the instanced scene {shownAs} cannot be imported ({e.Message}); skipped");
            return null;
        }
        int[] index = new int[s.Meshes.Count];
        for (int m = 0; m < s.Meshes.Count; m++)
        {
            ImportedMesh mesh = s.Meshes[m];
            index[m] = _meshes.Count;
            _meshes.Add(new MeshDesc
            {
                Name = $"{shownAs}:{mesh.Name}",
                Mesh = new TriangleMesh(mesh.Positions.Span, mesh.Indices.Span, mesh.Normals.Span, mesh.Uvs.Span),
            });
        }
        return (s, index);
    }

    private List<(int, GodotResource?)> Convert(GodotResource mesh, string who, Action<string> warn)
    {
        var result = new List<(int, GodotResource?)>();
        if (mesh.Get(GodotMeshSurface.PropertyKey) is not System.Collections.IEnumerable entries || mesh.Get(GodotMeshSurface.PropertyKey) is string)
        {
            warn($"{who}: the mesh has no surfaces; skipped");
            return result;
        }
        int k = 0;
        foreach (object? entry in entries)
        {
            string at = $"{who} surface {k++}";
            GodotMeshSurface? surface = entry as GodotMeshSurface ?? GodotSurfaceDecoder.Decode(entry, at, warn);
            if (surface is null) continue;
            if (surface.Primitive != GodotMeshSurface.Triangles)
            {
                warn($"{at}: primitive type {surface.Primitive} is not triangles; skipped");
                continue;
            }
            if (Validate(surface, at, warn) is not { } indices) continue;
            result.Add((_meshes.Count, surface.Material));
            _meshes.Add(new MeshDesc
            {
                Name = $"{mesh.Path ?? mesh.Id ?? "ArrayMesh"}:{k - 1}",
                Mesh = new TriangleMesh(surface.Positions, indices, surface.Normals, surface.Uvs),
            });
        }
        return result;
    }

    /// <summary>Counter-clockwise indices without degenerate or non-finite triangles, or null (reported) when none remain.</summary>
    private static int[]? Validate(GodotMeshSurface s, string who, Action<string> warn)
    {
        if (s.Positions.Length % 3 != 0 || (s.Normals.Length > 0 && s.Normals.Length != s.Positions.Length) || (s.Uvs.Length > 0 && s.Uvs.Length != 2 * s.VertexCount))
        {
            warn($"{who}: vertex, normal and UV arrays disagree in length; skipped");
            return null;
        }
        int[] ccw = s.CounterClockwiseIndices();
        var kept = new List<int>(ccw.Length);
        int dropped = 0;
        for (int t = 0; t < ccw.Length; t += 3)
        {
            if ((uint)ccw[t] >= (uint)s.VertexCount || (uint)ccw[t + 1] >= (uint)s.VertexCount || (uint)ccw[t + 2] >= (uint)s.VertexCount)
            {
                warn($"{who}: an index is out of range; skipped");
                return null;
            }
            Double3 a = P(s, ccw[t]), b = P(s, ccw[t + 1]), c = P(s, ccw[t + 2]);
            var n = Double3.Cross(b - a, c - a);
            if (!(n.Length() > 0) || !double.IsFinite(n.Length())) { dropped++; continue; }
            kept.Add(ccw[t]); kept.Add(ccw[t + 1]); kept.Add(ccw[t + 2]);
        }
        if (dropped > 0) warn($"{who}: {dropped} degenerate or non-finite triangle(s) skipped");
        if (kept.Count == 0) { warn($"{who}: no triangles; skipped"); return null; }
        return kept.ToArray();
    }

    private static Double3 P(GodotMeshSurface s, int v) => new(s.Positions[3 * v], s.Positions[3 * v + 1], s.Positions[3 * v + 2]);

    private static MaterialDesc ToMaterial(ImportedMaterial m, string file) => new()
    {
        Name = $"{file}:{m.Name}",
        BaseColor = m.BaseColor,
        Emission = m.Emission,
        BaseColorTexture = m.BaseColorTexture is { } t ? new TextureDesc(t.Image.Pixels, t.Image.Width, t.Image.Height) : null,
        EmissiveTexture = m.EmissiveTexture is { } e ? new TextureDesc(e.Image.Pixels, e.Image.Width, e.Image.Height) : null,
    };
}
