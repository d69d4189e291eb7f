using System;
using System.IO;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>Imports a mesh file by its extension: <c>.gltf</c>, <c>.glb</c> (glTF 2.0) or <c>.obj</c> (Wavefront, with .mtl).</summary>
public static class MeshImporter
{
    /// <summary>The extensions <see cref="Import"/> reads, lower case.</summary>
    public static readonly string[] SupportedExtensions = [".gltf", ".glb", ".obj"];

    /// <summary>Reads <paramref name="path"/> completely or not at all.</summary>
    /// <exception cref="MeshImportException">The file (or a file it references) is missing, unreadable or invalid.</exception>
    public static ImportedScene Import(string path)
    {
        ArgumentNullException.ThrowIfNull(path);
        string extension = Path.GetExtension(path).ToLowerInvariant();
        return extension switch
        {
            ".gltf" or ".glb" => GltfImporter.Import(path),
            ".obj" => ObjImporter.Import(path),
            _ => throw new MeshImportException(path, null,
                $"unsupported mesh file type '{extension}'; use one of {string.Join(", ", SupportedExtensions)}"),
        };
    }
}
