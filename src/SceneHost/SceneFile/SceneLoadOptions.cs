using System;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Hooks the scene loader calls for checks it cannot do itself.</summary>
public sealed class SceneLoadOptions
{
    /// <summary>
    /// Checks a field's <c>"n"</c> formula: returns null when it compiles, else a message (naming the column
    /// inside the formula). Null accepts every formula.
    /// </summary>
    public Func<string, string?>? ValidateExpression { get; init; }

    /// <summary>
    /// Decodes an equirect background image given its full path into linear RGB (3 floats per pixel,
    /// row-major, top row first). Null only checks that the file exists and leaves the pixels empty.
    /// </summary>
    public Func<string, (float[] rgb, int width, int height)>? LoadImage { get; init; }

    /// <summary>
    /// Imports a mesh file given its full path (called once per distinct file per load). Null uses
    /// <see cref="Meshes.MeshImporter.Import"/>; a host that reloads scenes can pass a memoising wrapper.
    /// </summary>
    public Func<string, Meshes.ImportedScene>? ImportMesh { get; init; }

    /// <summary>
    /// The frame of an animated scene to load (its <c>"animation"</c> applied at that frame); null loads an animated
    /// scene at its first frame. A frame for a scene without an animation is an error.
    /// </summary>
    public int? Frame { get; init; }

    /// <summary>These options with <see cref="Frame"/> set to <paramref name="frame"/>.</summary>
    public SceneLoadOptions AtFrame(int? frame) => new()
    {
        ValidateExpression = ValidateExpression, LoadImage = LoadImage, ImportMesh = ImportMesh, Frame = frame,
    };
}
