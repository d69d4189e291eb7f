using System;
using XPrimeRay.RendererCore.Fields.Expressions;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.Images;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.SceneHost;

/// <summary>Loads scene files with the real expression compiler and image decoder wired into validation.</summary>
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

    /// <summary>Reads and validates a scene file; throws <see cref="SceneFileException"/> on bad input.</summary>
    public static SceneDescription Load(string path) => SceneFileLoader.Load(path, Options);

    /// <summary>The scene bundled with the program, rendered when no scene is named.</summary>
    public static string DefaultScenePath => System.IO.Path.Combine(AppContext.BaseDirectory, "scenes", "default.json");
}
