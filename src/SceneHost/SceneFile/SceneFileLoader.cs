using System;
using System.IO;
using System.Text;
using XPrimeRay.RendererCore.Scene;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Loads a versioned JSON scene file (docs/SCENE_FORMAT.md) into a <see cref="SceneDescription"/>.
/// Every problem found is reported through one <see cref="SceneFileException"/>.
/// </summary>
public static class SceneFileLoader
{
    /// <summary>The only value of <c>"format"</c> this loader reads.</summary>
    public const string SupportedFormat = "xprimeray-scene/1";

    /// <summary>Loads <paramref name="path"/>; relative image paths resolve against its folder.</summary>
    /// <exception cref="SceneFileException">The file is unreadable, malformed or invalid.</exception>
    public static SceneDescription Load(string path, SceneLoadOptions? options = null)
    {
        byte[] bytes;
        try
        {
            bytes = File.ReadAllBytes(path);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            string full = SafeFullPath(path);
            throw new SceneFileException([new SceneFileError(path, 1, 1, "$", $"cannot read the scene file: {e.Message}",
                $"check that '{full}' exists and is readable")]);
        }
        string baseDirectory = Path.GetDirectoryName(SafeFullPath(path)) ?? Directory.GetCurrentDirectory();
        return LoadUtf8(bytes, path, baseDirectory, options);
    }

    /// <summary>Loads scene text as if read from <paramref name="virtualPath"/> (used in messages) in <paramref name="baseDirectory"/>.</summary>
    /// <exception cref="SceneFileException">The text is malformed or invalid.</exception>
    public static SceneDescription LoadFromString(string json, string virtualPath, string baseDirectory, SceneLoadOptions? options = null) =>
        LoadUtf8(Encoding.UTF8.GetBytes(json), virtualPath, baseDirectory, options);

    private static SceneDescription LoadUtf8(byte[] utf8, string file, string baseDirectory, SceneLoadOptions? options)
    {
        var diagnostics = new SceneDiagnostics(file);
        JsonNode? root = PositionedJsonParser.Parse(utf8, diagnostics);
        SceneDescription? scene = root is null ? null : SceneReader.Read(root, diagnostics, baseDirectory, options ?? new SceneLoadOptions());
        diagnostics.ThrowIfAny();
        return scene!;
    }

    private static string SafeFullPath(string path)
    {
        try { return Path.GetFullPath(path); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException) { return path; }
    }
}
