using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Accel.Mesh;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Meshes;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Turns a scene file's mesh objects into the scene's meshes, instances and materials.</summary>
internal static class SceneMeshes
{
    /// <summary>
    /// Adds the scene file's mesh objects to <paramref name="scene"/>: one <see cref="MeshDesc"/> per distinct imported
    /// mesh (shared by all its instances), one <see cref="MeshInstanceDesc"/> per placed part, and one material per
    /// distinct (file, material) pair actually used, appended after the scene's own materials. A file mesh without a
    /// material gets material 0; an object's <c>"material"</c> replaces the file's materials for all its parts. An
    /// object whose file places one part keeps the object's path; with several parts they are <c>path/0</c>, <c>path/1</c>, …
    /// </summary>
    public static SceneDescription Merge(SceneDescription scene, IReadOnlyList<MeshInstanceRef> refs)
    {
        if (refs.Count == 0) return scene;
        var meshes = new List<MeshDesc>();
        var meshIndex = new Dictionary<ImportedMesh, int>(ReferenceEqualityComparer.Instance);
        var materials = scene.Materials.ToList();
        var materialIndex = new Dictionary<(ImportedScene, int), int>();
        var instances = new List<MeshInstanceDesc>();
        foreach (MeshInstanceRef r in refs)
        {
            var parts = r.Parts().ToList();
            for (int k = 0; k < parts.Count; k++)
            {
                (ImportedMesh mesh, var worldFromLocal, int fileMaterial) = parts[k];
                if (!meshIndex.TryGetValue(mesh, out int mi))
                {
                    mi = meshes.Count;
                    meshIndex[mesh] = mi;
                    meshes.Add(new MeshDesc
                    {
                        Name = $"{r.MeshName}:{mesh.Name}",
                        Mesh = new TriangleMesh(mesh.Positions.Span, mesh.Indices.Span, mesh.Normals.Span, mesh.Uvs.Span),
                    });
                }
                int material = r.MaterialOverride ?? 0;
                if (r.MaterialOverride is null && fileMaterial >= 0 && !materialIndex.TryGetValue((r.Mesh, fileMaterial), out material))
                {
                    material = materials.Count;
                    materialIndex[(r.Mesh, fileMaterial)] = material;
                    materials.Add(ToMaterial(r.Mesh.Materials[fileMaterial], r.MeshName));
                }
                instances.Add(new MeshInstanceDesc
                {
                    Path = parts.Count == 1 ? r.Path : $"{r.Path}/{k}",
                    MeshIndex = mi,
                    WorldFromLocal = worldFromLocal,
                    MaterialIndex = material,
                });
            }
        }
        return scene with { Meshes = meshes, MeshInstances = instances, Materials = materials };
    }

    private static MaterialDesc ToMaterial(ImportedMaterial m, string meshName) => new()
    {
        Name = $"{meshName}:{m.Name}",
        BaseColor = m.BaseColor,
        Emission = m.Emission,
        BaseColorTexture = ToTexture(m.BaseColorTexture),
        EmissiveTexture = ToTexture(m.EmissiveTexture),
    };

    private static TextureDesc? ToTexture(ImportedTexture? t) => t is null ? null : new TextureDesc(t.Image.Pixels, t.Image.Width, t.Image.Height);
}
