using System.Collections.Generic;
using XPrimeRay.RendererCore.Common;
using XPrimeRay.SceneHost.Meshes;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// One <c>"type": "mesh"</c> object of a scene file: the imported file it places (shared by every instance of
/// the same file) and where; <see cref="SceneMeshes.Merge"/> turns them into the scene's meshes and instances.
/// </summary>
/// <param name="Path">Entity path <c>objects/&lt;name&gt;</c> (or <c>objects/&lt;index&gt;</c>), unique among all objects.</param>
/// <param name="MeshName">The key under the scene's <c>"meshes"</c>.</param>
/// <param name="SourceFile">The mesh file's full path.</param>
/// <param name="Mesh">The imported file; the same instance for every object naming the same file.</param>
/// <param name="WorldFromLocal">The object's <c>"transform"</c>: Translation · Rotation(Euler XYZ degrees) · Scale; identity when absent.</param>
/// <param name="MaterialOverride">Index into <c>SceneDescription.Materials</c> replacing the file's materials, or null to keep them.</param>
public sealed record MeshInstanceRef(string Path, string MeshName, string SourceFile, ImportedScene Mesh, Affine3 WorldFromLocal,
    int? MaterialOverride)
{
    /// <summary>
    /// Every mesh of the file placed in the scene: <c>WorldFromLocal ∘ instance.WorldFromLocal</c> for each of the
    /// file's own instances, with the file's material index (−1 for none) of that mesh.
    /// </summary>
    public IEnumerable<(ImportedMesh Mesh, Affine3 WorldFromLocal, int FileMaterialIndex)> Parts()
    {
        foreach (ImportedInstance instance in Mesh.Instances)
        {
            ImportedMesh mesh = Mesh.Meshes[instance.MeshIndex];
            yield return (mesh, WorldFromLocal.Compose(instance.WorldFromLocal), mesh.MaterialIndex);
        }
    }
}
