using System;
using System.Collections.Generic;
using System.Text.Json;
using XPrimeRay.RendererCore.Common;
using static XPrimeRay.SceneHost.Meshes.GltfJson;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// glTF 2.0 without SharpGLTF, for the common case: triangle meshes with float positions, normals and TEXCOORD_0,
/// unsigned byte, short or int indices, untextured materials (base colour and emissive factors) and a node tree of TRS or
/// matrix transforms, with buffers in a .glb's BIN chunk, external files or base64 data URIs. The JSON is read with
/// System.Text.Json and the accessors as spans over the buffers (<see cref="GltfBuffers"/>); a cold import then costs the
/// file's bytes, not the JIT compilation of SharpGLTF and its validation (which had made the first glTF import of a process
/// five times slower than later ones).
/// </summary>
/// <remarks>
/// The result equals what <see cref="GltfImporter"/> builds through SharpGLTF, mesh for mesh and bit for bit (the
/// element-level checks, their messages, the node walk and the mesh assembly are the same code; floats in the JSON are
/// parsed as SharpGLTF parses them). A file that uses anything else — textures or images, extensions, skins, animations,
/// morph targets, sparse, normalised or quantised accessors — or whose JSON or buffer layout is not as glTF 2.0 requires
/// returns null from <see cref="TryRead"/> and goes to SharpGLTF, which reads it or says what is wrong.
/// </remarks>
internal static class GltfFastReader
{
    /// <summary>The scene, or null when the file needs SharpGLTF.</summary>
    /// <exception cref="MeshImportException">An element-level defect the SharpGLTF path reports the same way (an index out
    /// of range, a NaN, a primitive without POSITION).</exception>
    public static ImportedScene? TryRead(GltfSource file, ReadOnlyMemory<byte> json, bool isGlb, string path)
    {
        try
        {
            using var doc = JsonDocument.Parse(json, new JsonDocumentOptions { MaxDepth = 256 });
            return Read(Object(doc.RootElement, "the document"), file, isGlb, path);
        }
        catch (MeshImportException) { throw; }
        catch (Exception e) when (e is not OutOfMemoryException) // declined, or JSON the preflight let through but not of glTF's shape
        {
            return null;
        }
    }

    private static ImportedScene Read(JsonElement root, GltfSource file, bool isGlb, string path)
    {
        JsonElement asset = root.TryGetProperty("asset", out JsonElement a) ? Object(a, "asset") : throw Decline("no asset");
        if (String(asset, "version") != "2.0" || Has(asset, "minVersion")) throw Decline("asset version");
        foreach (string unsupported in (string[])["extensionsUsed", "extensionsRequired", "textures", "images", "samplers", "skins", "animations"])
            if (Items(root, unsupported).Length > 0) throw Decline(unsupported);

        var stats = new ImportStats();
        List<ImportedMaterial> materials = Materials(root);
        using var buffers = new GltfBuffers(root, file, isGlb, path);
        JsonElement[] meshes = Items(root, "meshes");
        var meshList = new List<ImportedMesh>();
        var meshOf = new List<int[]>(); // glTF mesh → its primitives' indices in meshList, −1 where skipped
        for (int m = 0; m < meshes.Length; m++)
        {
            JsonElement mesh = Object(meshes[m], "mesh");
            if (Has(mesh, "extensions") || Has(mesh, "weights")) throw Decline("mesh extensions or weights");
            JsonElement[] primitives = Items(mesh, "primitives");
            if (primitives.Length == 0) throw Decline("mesh without primitives");
            string? name = String(mesh, "name");
            int[] kept = new int[primitives.Length];
            for (int p = 0; p < primitives.Length; p++)
            {
                ImportedMesh? im = Primitive(Object(primitives[p], "primitive"), m, name, p, primitives.Length, buffers, materials.Count, path, stats);
                kept[p] = im is null ? -1 : meshList.Count;
                if (im is not null) meshList.Add(im);
            }
            meshOf.Add(kept);
        }
        var instances = new List<ImportedInstance>();
        (int[][] children, string?[] names, Affine3[] locals, int[] meshOfNode, int[] parent) = Nodes(root, meshes.Length);
        foreach ((int node, Affine3 world, string nodePath) in GltfNodes.Flatten(Roots(root, children, parent), children, names, locals))
        {
            if (meshOfNode[node] < 0) continue;
            foreach (int index in meshOf[meshOfNode[node]])
                if (index >= 0) instances.Add(new ImportedInstance(index, world, nodePath));
        }
        return new ImportedScene(path, meshList, materials, instances, stats);
    }

    private static ImportedMesh? Primitive(JsonElement primitive, int meshIndex, string? meshName, int index, int primitiveCount,
        GltfBuffers buffers, int materialCount, string path, ImportStats stats)
    {
        if (Has(primitive, "targets") || Has(primitive, "extensions")) throw Decline("morph targets or primitive extensions");
        string where = GltfPrimitiveReader.Where(meshIndex, meshName, index);
        long mode = Integer(primitive, "mode", 4);
        if (mode > 6) throw Decline("mode");
        int material = Index(primitive, "material", materialCount);
        JsonElement attributes = primitive.TryGetProperty("attributes", out JsonElement at) ? Object(at, "attributes") : throw Decline("no attributes");
        int accessors = buffers.AccessorCount;
        int positionIndex = Index(attributes, "POSITION", accessors), normalIndex = Index(attributes, "NORMAL", accessors);
        int uvIndex = Index(attributes, "TEXCOORD_0", accessors), indicesIndex = Index(primitive, "indices", accessors);
        if (!GltfPrimitiveReader.IsTriangles((int)mode))
        {
            stats.NonTrianglePrimitivesSkipped++;
            return null;
        }
        if (positionIndex < 0) throw new MeshImportException(path, null, $"{where} has no POSITION attribute");
        // The same order of reads and checks as GltfPrimitiveReader, so a file with several defects is named alike.
        float[] positions = buffers.Vectors(positionIndex, 3);
        GltfPrimitiveReader.CheckFinite(positions, 3, positionIndex, "POSITION", where, path);
        int vertexCount = positions.Length / 3;
        float[]? normals = null, uvs = null;
        if (normalIndex >= 0)
        {
            normals = buffers.Vectors(normalIndex, 3);
            GltfPrimitiveReader.CheckFinite(normals, 3, normalIndex, "NORMAL", where, path);
        }
        if (uvIndex >= 0)
        {
            uvs = buffers.Vectors(uvIndex, 2);
            GltfPrimitiveReader.CheckFinite(uvs, 2, uvIndex, "TEXCOORD_0", where, path);
        }
        GltfPrimitiveReader.CheckCount(normals, 3, vertexCount, "NORMAL", where, path);
        GltfPrimitiveReader.CheckCount(uvs, 2, vertexCount, "TEXCOORD_0", where, path);
        int[] raw;
        if (indicesIndex < 0) raw = GltfPrimitiveReader.Sequence(vertexCount);
        else
        {
            raw = buffers.Indices(indicesIndex);
            GltfPrimitiveReader.CheckIndices(raw, vertexCount, indicesIndex, where, path);
        }
        return GltfPrimitiveReader.Assemble(GltfPrimitiveReader.MeshName(meshIndex, meshName), primitiveCount, index, (int)mode,
            positions, raw, normals, uvs, material, stats);
    }

    /// <summary>Untextured materials: base colour factor (default 1, 1, 1, 1) and emissive factor (default 0, 0, 0).</summary>
    private static List<ImportedMaterial> Materials(JsonElement root)
    {
        JsonElement[] items = Items(root, "materials");
        var result = new List<ImportedMaterial>(items.Length);
        for (int i = 0; i < items.Length; i++)
        {
            JsonElement m = Object(items[i], "material");
            if (Has(m, "extensions") || Has(m, "emissiveTexture") || Has(m, "normalTexture") || Has(m, "occlusionTexture")) throw Decline("textured material");
            float[] bc = [1, 1, 1, 1];
            if (m.TryGetProperty("pbrMetallicRoughness", out JsonElement pbr))
            {
                Object(pbr, "pbrMetallicRoughness");
                if (Has(pbr, "baseColorTexture") || Has(pbr, "metallicRoughnessTexture") || Has(pbr, "extensions")) throw Decline("textured material");
                bc = Floats(pbr, "baseColorFactor", 4) ?? bc;
            }
            float[] em = Floats(m, "emissiveFactor", 3) ?? [0, 0, 0];
            string? name = String(m, "name");
            result.Add(new ImportedMaterial
            {
                Name = string.IsNullOrEmpty(name) ? $"material{i}" : name,
                BaseColor = new Double3(bc[0], bc[1], bc[2]),
                BaseAlpha = bc[3],
                Emission = new Double3(em[0], em[1], em[2]),
            });
        }
        return result;
    }

    /// <summary>
    /// Every node's children, name, local transform and mesh (−1 for none). A tree is required: a node with two parents
    /// or on a cycle declines (SharpGLTF rejects such a file).
    /// </summary>
    private static (int[][] Children, string?[] Names, Affine3[] Locals, int[] Mesh, int[] Parent) Nodes(JsonElement root, int meshCount)
    {
        JsonElement[] items = Items(root, "nodes");
        int n = items.Length;
        int[][] children = new int[n][];
        string?[] names = new string?[n];
        var locals = new Affine3[n];
        int[] mesh = new int[n];
        int[] parent = new int[n];
        Array.Fill(parent, -1);
        for (int i = 0; i < n; i++)
        {
            JsonElement node = Object(items[i], "node");
            if (Has(node, "skin") || Has(node, "extensions")) throw Decline("skinned or extended node");
            children[i] = Indices(node, "children", n);
            foreach (int c in children[i])
            {
                if (parent[c] >= 0 || c == i) throw Decline("not a tree");
                parent[c] = i;
            }
            names[i] = String(node, "name");
            mesh[i] = Index(node, "mesh", meshCount);
            locals[i] = Local(node);
        }
        for (int i = 0; i < n; i++) // with one parent each, a cycle is a walk upwards longer than the node count
        {
            int steps = 0;
            for (int p = parent[i]; p >= 0; p = parent[p])
                if (++steps > n) throw Decline("not a tree");
        }
        return (children, names, locals, mesh, parent);
    }

    /// <summary>The node's local transform, as <see cref="GltfNodes.Local"/> computes it from SharpGLTF's node.</summary>
    private static Affine3 Local(JsonElement node)
    {
        float[]? matrix = Floats(node, "matrix", 16);
        float[]? t = Floats(node, "translation", 3), r = Floats(node, "rotation", 4), s = Floats(node, "scale", 3);
        if (matrix is not null)
        {
            if (t is not null || r is not null || s is not null) throw Decline("matrix and TRS");
            var m = new System.Numerics.Matrix4x4(matrix[0], matrix[1], matrix[2], matrix[3], matrix[4], matrix[5], matrix[6], matrix[7],
                matrix[8], matrix[9], matrix[10], matrix[11], matrix[12], matrix[13], matrix[14], matrix[15]);
            if (!m.IsIdentity) return GltfNodes.FromMatrix(m);
        }
        t ??= [0, 0, 0]; r ??= [0, 0, 0, 1]; s ??= [1, 1, 1];
        return GltfNodes.Trs(new Double3(t[0], t[1], t[2]), r[0], r[1], r[2], r[3], new Double3(s[0], s[1], s[2]));
    }

    /// <summary>The default scene's root nodes (the first scene's when none is named default), or every parentless node.</summary>
    private static IEnumerable<int> Roots(JsonElement root, int[][] children, int[] parent)
    {
        JsonElement[] scenes = Items(root, "scenes");
        int scene = Index(root, "scene", scenes.Length);
        if (scene < 0 && scenes.Length > 0) scene = 0;
        if (scene < 0) return GltfNodes.RootsWithoutScene(children);
        int[] roots = Indices(Object(scenes[scene], "scene"), "nodes", children.Length);
        var distinct = new HashSet<int>(roots);
        if (distinct.Count != roots.Length) throw Decline("a scene names a node twice");
        foreach (int node in roots)
            if (parent[node] >= 0) throw Decline("a scene root has a parent");
        return roots;
    }
}
