using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost.Meshes;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// The scene's <c>"meshes"</c>: name → imported file. Each file is imported once per load however many names and
/// objects use it; a failed import is reported at its <c>"file"</c> value and silences errors about its users.
/// </summary>
internal sealed class MeshLibrary
{
    private readonly Dictionary<string, (string File, ImportedScene? Scene)> _byName = new(StringComparer.Ordinal);

    public static MeshLibrary Read(JsonNode? map, SceneDiagnostics d, string baseDirectory, SceneLoadOptions options)
    {
        var library = new MeshLibrary();
        if (map is null) return library;
        if (map.Kind != JsonKind.Object)
        {
            JsonValueReader.TypeErrorRef<MeshLibrary>(map, d, "an object mapping mesh names to mesh files",
                "write { \"teapot\": { \"file\": \"models/teapot.glb\" } }");
            return library;
        }
        Func<string, ImportedScene> import = options.ImportMesh ?? MeshImporter.Import;
        var byFile = new Dictionary<string, ImportedScene?>(StringComparer.Ordinal);
        foreach (JsonMember m in map.Members)
        {
            if (m.Key.Trim().Length == 0)
            {
                d.Error(m.Line, m.Column, m.Path, "a mesh name is empty", "give the mesh a non-empty name");
                continue;
            }
            if (NameCheck.Problem(m.Key) is { } badName)
            {
                d.Error(m.Line, m.Column, m.Path, badName, NameCheck.Fix);
                continue;
            }
            var o = ObjectReader.Open(m.Value, "meshFile", $"mesh '{m.Key}'", d);
            if (o is null) { library._byName[m.Key] = ("", null); continue; }
            if (o.Get("file") is null)
            {
                o.Error("file", $"mesh '{m.Key}' needs a 'file'", "add \"file\": \"models/teapot.glb\" (relative to the scene file's folder)");
                library._byName[m.Key] = ("", null);
                continue;
            }
            string? file = o.String("file");
            string resolved = file is null ? "" : Resolve(o, file, baseDirectory);
            if (resolved.Length > 0 && !byFile.ContainsKey(resolved)) byFile[resolved] = Import(o, resolved, import);
            library._byName[m.Key] = (resolved, resolved.Length > 0 ? byFile[resolved] : null);
        }
        return library;
    }

    private static string Resolve(ObjectReader o, string file, string baseDirectory)
    {
        string ext = Path.GetExtension(file).ToLowerInvariant();
        if (!MeshImporter.SupportedExtensions.Contains(ext))
        {
            o.Error("file", $"'{file}' is not a mesh file type this loader reads",
                $"use one of {string.Join(", ", MeshImporter.SupportedExtensions)} (export glTF from Blender or Godot)");
            return "";
        }
        string resolved;
        try { resolved = Path.GetFullPath(Path.Combine(baseDirectory, file)); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException)
        {
            o.Error("file", $"'{file}' is not a usable path: {e.Message}", "write a relative or absolute file path");
            return "";
        }
        if (Files.ReferencePolicy.Violation(resolved, file) is { } outside)
        {
            o.Error("file", outside, Files.ReferencePolicy.Fix);
            return "";
        }
        if (File.Exists(resolved)) return resolved;
        o.Error("file", $"the mesh file '{resolved}' does not exist", "check the name; relative paths are resolved against the scene file's folder");
        return "";
    }

    private static ImportedScene? Import(ObjectReader o, string resolved, Func<string, ImportedScene> import)
    {
        try
        {
            return import(resolved);
        }
        catch (MeshImportException e)
        {
            o.Error("file", $"cannot import the mesh file: {e.Message}", "fix or re-export the mesh file");
            return null;
        }
    }

    /// <summary>
    /// The file behind the mesh name <paramref name="reference"/>; null after reporting an unknown name, or silently when the file
    /// itself failed (already reported).
    /// </summary>
    public (string File, ImportedScene Scene)? Resolve(JsonNode reference, SceneDiagnostics d)
    {
        if (reference.Kind != JsonKind.String)
            return JsonValueReader.TypeError<(string, ImportedScene)>(reference, d, "a mesh name", "write \"mesh\": \"teapot\"");
        if (_byName.TryGetValue(reference.Text, out var entry))
            return entry.Scene is null ? null : (entry.File, entry.Scene);
        string? close = KeySuggester.Closest(reference.Text, _byName.Keys);
        string known = _byName.Count == 0 ? "no meshes are defined" : $"known meshes: {string.Join(", ", _byName.Keys)}";
        d.Error(reference, $"unknown mesh '{reference.Text}'",
            (close is null ? "" : $"did you mean '{close}'? ") + known + "; define it under \"meshes\" as { \"file\": \"…\" }");
        return null;
    }
}
