using System;
using System.Collections.Generic;
using System.IO;
using System.Numerics;
using SharpGLTF.Schema2;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// glTF 2.0 (.gltf with external or data-URI buffers, and .glb): <see cref="GltfFastReader"/> for what it covers
/// (untextured triangle meshes, the common case), SharpGLTF for the rest. Either way: the default scene's node
/// hierarchy flattened to world transforms (TRS or matrix, composed in double), every mesh primitive in
/// triangles, strip or fan mode (points/lines are skipped and counted), POSITION / NORMAL / TEXCOORD_0,
/// indexed or not, and pbrMetallicRoughness base colour and emissive factors and textures. glTF is
/// right-handed, +Y up, metres: the renderer's convention, so nothing is converted.
/// </summary>
internal static class GltfImporter
{
    public static ImportedScene Import(string path)
    {
        GltfSource source;
        try { source = GltfSource.Open(path, "glTF file"); }
        catch (Exception e) when (e is FileNotFoundException or DirectoryNotFoundException)
        {
            throw new MeshImportException(path, null, "the glTF file does not exist", e);
        }
        catch (Files.InputFileException e)
        {
            throw new MeshImportException(path, null, e.Message, e);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            throw new MeshImportException(path, null, $"cannot read the glTF file: {e.Message}", e);
        }
        using (source)
        {
            ReadOnlyMemory<byte> json = GltfPreflight.Json(source.Head, source.Length, path, out bool isGlb);
            GltfPreflight.CheckReferences(json, path, isGlb);
            if (GltfFastReader.TryRead(source, json, isGlb, path) is { } fast) return fast;
        }
        return ImportWithSharpGltf(path);
    }

    /// <summary>The SharpGLTF path, for files <see cref="GltfFastReader"/> does not cover (and for tests that compare the two).</summary>
    internal static ImportedScene ImportWithSharpGltf(string path)
    {
        // SharpGLTF's validation (TryFix repairs what exporters commonly get slightly wrong) catches far more
        // than we check, but names elements tersely. When it rejects a file, re-read it unvalidated and run our
        // own element-level checks: their message wins when they find the defect, SharpGLTF's otherwise.
        Exception? rejected = null;
        ModelRoot model;
        try { model = Read(path, SharpGLTF.Validation.ValidationMode.TryFix); }
        catch (Exception e) when (e is not OutOfMemoryException)
        {
            rejected = e;
            try { model = Read(path, SharpGLTF.Validation.ValidationMode.Skip); }
            catch (Exception) when (e is not OutOfMemoryException) { throw Invalid(path, e); }
        }
        ImportedScene scene;
        try { scene = Build(model, path); }
        catch (MeshImportException) { throw; }
        catch (Exception e) when (e is not OutOfMemoryException) { throw Invalid(path, rejected ?? e); }
        if (rejected is not null) throw Invalid(path, rejected);
        return scene;
    }

    private static ImportedScene Build(ModelRoot model, string path)
    {
        var stats = new ImportStats();
        List<ImportedMaterial> materials = GltfMaterials.Read(model, path, stats);
        var meshes = new List<ImportedMesh>();
        // (glTF mesh, primitive) → index in meshes, or −1 when the primitive was skipped.
        var meshOf = new Dictionary<(int, int), int>();
        foreach (Mesh mesh in model.LogicalMeshes)
            foreach (MeshPrimitive primitive in mesh.Primitives)
            {
                ImportedMesh? m = GltfPrimitiveReader.Read(mesh, primitive, path, stats);
                meshOf[(mesh.LogicalIndex, primitive.LogicalIndex)] = m is null ? -1 : meshes.Count;
                if (m is not null) meshes.Add(m);
            }
        var instances = new List<ImportedInstance>();
        foreach ((int node, Affine3 world, string nodePath) in GltfNodes.Flatten(model))
        {
            if (model.LogicalNodes[node].Mesh is not { } mesh) continue;
            foreach (MeshPrimitive primitive in mesh.Primitives)
                if (meshOf[(mesh.LogicalIndex, primitive.LogicalIndex)] is var index and >= 0)
                    instances.Add(new ImportedInstance(index, world, nodePath));
        }
        return new ImportedScene(path, meshes, materials, instances, stats);
    }

    private static MeshImportException Invalid(string path, Exception e) =>
        e as MeshImportException ?? new MeshImportException(path, null, $"invalid glTF: {QuotedText.Without(e.Message)}", e);

    private static ModelRoot Read(string path, SharpGLTF.Validation.ValidationMode validation) =>
        ModelRoot.Load(path, new ReadSettings { Validation = validation });
}
