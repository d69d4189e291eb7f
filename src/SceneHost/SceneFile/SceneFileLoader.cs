using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Animation;
using XPrimeRay.SceneHost.Files;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Loads a versioned JSON scene file (docs/SCENE_FORMAT.md) into a <see cref="SceneDescription"/>.
/// Every problem found is reported through one <see cref="SceneFileException"/>.
/// </summary>
public static class SceneFileLoader
{
    /// <summary>The only value of <c>"format"</c> this loader reads.</summary>
    public const string SupportedFormat = "xprimeray-scene/1";

    /// <summary>
    /// Loads <paramref name="path"/>, its <c>"mesh"</c> objects included (their files imported once each); relative image
    /// and mesh paths resolve against its folder. <see cref="SceneLoading.Load(string)"/> is this with the real expression
    /// compiler and image decoder as options.
    /// </summary>
    /// <exception cref="SceneFileException">The file is unreadable, malformed or invalid, or a mesh file cannot be imported (reported at its <c>"file"</c> value).</exception>
    public static SceneDescription Load(string path, SceneLoadOptions? options = null)
    {
        (SceneDescription scene, IReadOnlyList<MeshInstanceRef> meshes) = LoadWithMeshes(path, options);
        return SceneMeshes.Merge(scene, meshes);
    }

    /// <summary>As <see cref="Load"/>, with the mesh objects as references in file order, not yet merged into the scene.</summary>
    internal static (SceneDescription Scene, IReadOnlyList<MeshInstanceRef> MeshInstances) LoadWithMeshes(string path, SceneLoadOptions? options = null)
    {
        byte[] bytes = ReadScene(path, "$");
        string baseDirectory = Path.GetDirectoryName(SafeFullPath(path)) ?? Directory.GetCurrentDirectory();
        return LoadUtf8(bytes, path, baseDirectory, options);
    }

    /// <summary>Loads scene text as if read from <paramref name="virtualPath"/> (used in messages) in <paramref name="baseDirectory"/>.</summary>
    /// <exception cref="SceneFileException">The text is malformed or invalid.</exception>
    public static SceneDescription LoadFromString(string json, string virtualPath, string baseDirectory, SceneLoadOptions? options = null)
    {
        (SceneDescription scene, IReadOnlyList<MeshInstanceRef> meshes) = LoadWithMeshesFromString(json, virtualPath, baseDirectory, options);
        return SceneMeshes.Merge(scene, meshes);
    }

    /// <summary>As <see cref="LoadFromString"/>, with the mesh objects as references (see <see cref="LoadWithMeshes"/>).</summary>
    /// <exception cref="SceneFileException">The text is malformed or invalid.</exception>
    internal static (SceneDescription Scene, IReadOnlyList<MeshInstanceRef> MeshInstances) LoadWithMeshesFromString(string json,
        string virtualPath, string baseDirectory, SceneLoadOptions? options = null) =>
        LoadUtf8(Encoding.UTF8.GetBytes(json), virtualPath, baseDirectory, options);

    /// <summary>
    /// The bytes of a scene file (JSON or .tscn): a regular file within <see cref="InputLimits.SceneFileBytes"/>, else one
    /// <see cref="SceneFileException"/> at line 1 (located at <paramref name="where"/>).
    /// </summary>
    internal static byte[] ReadScene(string path, string where)
    {
        try
        {
            return InputFile.ReadAllBytes(path, InputLimits.SceneFileBytes, "scene file");
        }
        catch (InputFileException e)
        {
            throw new SceneFileException([new SceneFileError(path, 1, 1, where, e.Message, "")]);
        }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException or ArgumentException or NotSupportedException)
        {
            string full = SafeFullPath(path);
            throw new SceneFileException([new SceneFileError(path, 1, 1, where, $"cannot read the scene file: {e.Message}",
                $"check that '{full}' exists and is readable")]);
        }
    }

    /// <summary>Null when <paramref name="utf8"/> is well-formed UTF-8, else the error at the first bad byte.</summary>
    internal static SceneFileError? InvalidUtf8(byte[] utf8, string file, string where)
    {
        long bad = Utf8Text.FirstInvalidByte(utf8);
        if (bad < 0) return null;
        (int line, int column) = new LineMap(utf8).At(bad);
        return new SceneFileError(file, line, column, where, $"byte {bad} (0x{utf8[bad]:X2}) is not valid UTF-8",
            "save the file as UTF-8; scene files are text");
    }

    private static (SceneDescription, IReadOnlyList<MeshInstanceRef>) LoadUtf8(byte[] utf8, string file, string baseDirectory, SceneLoadOptions? options)
    {
        if (InvalidUtf8(utf8, file, "$") is { } invalid) throw new SceneFileException([invalid]);
        var diagnostics = new SceneDiagnostics(file);
        JsonNode? root = PositionedJsonParser.Parse(utf8, diagnostics);
        options ??= new SceneLoadOptions();
        if (root is { Kind: JsonKind.Object }) ApplyAnimation(root, diagnostics, options.Frame);
        else if (root is not null && options.Frame is { } f)
            diagnostics.Error(root, $"frame {f} was asked for, but the file is not a scene object", "render a scene file that has an \"animation\"");
        (SceneDescription? scene, IReadOnlyList<MeshInstanceRef> meshes) = root is null
            ? (null, [])
            : SceneReader.Read(root, diagnostics, baseDirectory, options);
        diagnostics.ThrowIfAny();
        return (scene!, meshes);
    }

    /// <summary>
    /// The <c>"animation"</c> of the scene file at <paramref name="path"/> (null for a still scene), with every keyframe
    /// checked: the scene is read at each key's frame (the first or last frame of the shot for a key beyond it), so a key whose value the scene cannot take (a field of view out
    /// of range, a target the scene lacks) is reported at that key's line and column before anything is rendered.
    /// </summary>
    /// <exception cref="SceneFileException">The file is unreadable or malformed, or its animation or a keyframe is invalid.</exception>
    public static AnimationDesc? ReadAnimation(string path, SceneLoadOptions? options = null)
    {
        byte[] bytes = ReadScene(path, "$");
        if (InvalidUtf8(bytes, path, "$") is { } invalid) throw new SceneFileException([invalid]);
        var diagnostics = new SceneDiagnostics(path);
        JsonNode? root = PositionedJsonParser.Parse(bytes, diagnostics);
        ReadAnimation? animation = root is { Kind: JsonKind.Object } ? AnimationReader.Read(root, diagnostics) : null;
        diagnostics.ThrowIfAny();
        if (animation is null) return null;
        string baseDirectory = Path.GetDirectoryName(SafeFullPath(path)) ?? Directory.GetCurrentDirectory();
        var errors = new List<SceneFileError>();
        // Keys outside the shot are checked through the frames nearest them that are rendered.
        AnimationDesc a = animation.Desc;
        foreach (int frame in a.Tracks.SelectMany(t => t.Keys).Select(k => Math.Clamp(k.Frame, a.FirstFrame, a.LastFrame)).Append(a.FirstFrame).Distinct().Order())
        {
            try { LoadUtf8(bytes, path, baseDirectory, (options ?? new SceneLoadOptions()).AtFrame(frame)); }
            catch (SceneFileException e) { errors.AddRange(e.Errors.Where(x => !errors.Contains(x))); }
        }
        if (errors.Count > 0) throw new SceneFileException(errors);
        return animation.Desc;
    }

    /// <summary>Replaces <paramref name="root"/> by the still scene of <paramref name="frame"/> (the first frame when null).</summary>
    private static void ApplyAnimation(JsonNode root, SceneDiagnostics diagnostics, int? frame)
    {
        ReadAnimation? animation = AnimationReader.Read(root, diagnostics);
        if (animation is null)
        {
            if (frame is { } f)
                diagnostics.Error(root, $"frame {f} was asked for, but the scene has no \"animation\"", "add an \"animation\" section (docs/SCENE_FORMAT.md, Animation) or render without --frames");
            return;
        }
        if (diagnostics.HasErrors) return;
        int at = frame ?? animation.Desc.FirstFrame;
        if (at < animation.Desc.FirstFrame || at > animation.Desc.LastFrame)
        {
            JsonNode frames = root.Find("animation")!.Value.Find("frames")!.Value;
            diagnostics.Error(frames, $"frame {at} lies outside the animation's frames {animation.Desc.FirstFrame}..{animation.Desc.LastFrame}",
                $"render frames {animation.Desc.FirstFrame}..{animation.Desc.LastFrame}, or widen \"frames\"");
            return;
        }
        AnimationApplier.Apply(root, animation, at, diagnostics);
    }

    private static string SafeFullPath(string path)
    {
        try { return Path.GetFullPath(path); }
        catch (Exception e) when (e is ArgumentException or NotSupportedException or PathTooLongException) { return path; }
    }
}
