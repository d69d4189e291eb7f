using System;

namespace XPrimeRay.RendererCore.Scene;

/// <summary>
/// A decoded texture in linear RGB: <see cref="Pixels"/> holds Width·Height·3 floats, top row first, so UV (0, 0)
/// is the top-left corner (glTF's convention). Sampled bilinearly with wrap-around.
/// </summary>
public sealed record TextureDesc
{
    public TextureDesc(float[] pixels, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(pixels);
        if (width <= 0 || height <= 0) throw new ArgumentException($"texture size must be positive (got {width}x{height})");
        if (pixels.Length != (long)width * height * 3)
            throw new ArgumentException($"texture of {width}x{height} needs {(long)width * height * 3} floats, got {pixels.Length}", nameof(pixels));
        Pixels = pixels; Width = width; Height = height;
    }

    public float[] Pixels { get; }
    public int Width { get; }
    public int Height { get; }
}
