using System;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// A mesh file could not be imported. The message names the file, the line (OBJ/MTL) or the glTF element,
/// and what is wrong, e.g. <c>cube.obj:12: face index 9 out of range (8 vertices)</c> or
/// <c>scene.gltf: buffer 0 'data.bin' is missing (looked for '/models/data.bin')</c>.
/// </summary>
public sealed class MeshImportException : Exception
{
    public MeshImportException(string file, int? line, string problem, Exception? inner = null)
        : base((line is { } l ? $"{file}:{l}: " : $"{file}: ") + problem, inner)
    {
        File = file;
        Line = line;
        Problem = problem;
    }

    /// <summary>The file as the caller named it (a referenced .mtl or .bin names itself, not the importing file).</summary>
    public string File { get; }

    /// <summary>1-based line for text formats (OBJ, MTL); null for glTF, whose messages name the element instead.</summary>
    public int? Line { get; }

    /// <summary>What is wrong, without the file prefix.</summary>
    public string Problem { get; }
}
