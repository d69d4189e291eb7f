using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.SceneHost;

/// <summary>
/// The scene-loading entry point of every front door that reads scene files: <see cref="SceneFileLoader"/> with the real
/// expression compiler and image decoder wired into validation, an animation frame and <c>--confine</c>.
/// </summary>
public static class SceneLoading
{
    /// <summary>Loader options that compile Expression curves and decode background images during validation.</summary>
    public static SceneLoadOptions Options { get; } = new()
    {
        ValidateExpression = formula =>
            CompiledIndexExpression.TryValidate(formula, out ExpressionException? error) ? null : error!.Message,
        LoadImage = path =>
        {
            LinearRgbImage image = ImageLoader.Load(path);
            return (image.Pixels, image.Width, image.Height);
        },
    };

    /// <summary>Reads and validates a scene file, mesh objects included; throws <see cref="SceneFileException"/> on bad input.</summary>
    public static SceneDescription Load(string path) => Load(path, frame: null);

    /// <summary>As <see cref="Load(string)"/>, an animated scene at <paramref name="frame"/> (<see cref="SceneLoadOptions.Frame"/>).</summary>
    public static SceneDescription Load(string path, int? frame)
    {
        return SceneFileLoader.Load(path, frame is null ? Options : Options.AtFrame(frame));
    }

    /// <summary>As <see cref="Load(string, int?)"/>; with <paramref name="confine"/> every file the scene references must lie in its folder (<see cref="Files.ReferencePolicy"/>).</summary>
    public static SceneDescription Load(string path, bool confine, int? frame = null)
    {
        if (!confine) return Load(path, frame);
        using (Files.ReferencePolicy.Confine(System.IO.Path.GetDirectoryName(System.IO.Path.GetFullPath(path)) ?? "."))
            return Load(path, frame);
    }

    /// <summary>The scene bundled with the program, rendered when no scene is named.</summary>
    public static string DefaultScenePath => System.IO.Path.Combine(AppContext.BaseDirectory, "scenes", "default.json");
}
