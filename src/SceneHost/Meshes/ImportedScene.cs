using System.Collections.Generic;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// Everything imported from one mesh file, independent of the renderer: meshes in their own space, materials,
/// and instances placing meshes in the file's space. Right-handed, +Y up, metres (glTF's convention, and
/// Blender's and Godot's OBJ export default), the same as the scene file's.
/// </summary>
public sealed class ImportedScene
{
    internal ImportedScene(string sourcePath, IReadOnlyList<ImportedMesh> meshes, IReadOnlyList<ImportedMaterial> materials,
        IReadOnlyList<ImportedInstance> instances, ImportStats stats)
    {
        SourcePath = sourcePath; Meshes = meshes; Materials = materials; Instances = instances; Stats = stats;
    }

    /// <summary>The file as the caller named it.</summary>
    public string SourcePath { get; }
    /// <summary>Each mesh has one material; a glTF mesh with several primitives becomes several meshes.</summary>
    public IReadOnlyList<ImportedMesh> Meshes { get; }
    public IReadOnlyList<ImportedMaterial> Materials { get; }
    /// <summary>glTF: one per (node, primitive) of the default scene; OBJ: one identity instance per mesh.</summary>
    public IReadOnlyList<ImportedInstance> Instances { get; }
    public ImportStats Stats { get; }
}
