using System;

namespace XPrimeRay.SceneHost.Images;

/// <summary>Linear-light RGB image: <see cref="Pixels"/> holds Width·Height·3 floats, rows top to bottom.</summary>
public sealed record LinearRgbImage
{
    public LinearRgbImage(float[] pixels, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(pixels);
        if (width <= 0 || height <= 0)
            throw new ArgumentException($"Image dimensions must be positive, got {width}x{height}.");
        if (pixels.Length != (long)width * height * 3)
            throw new ArgumentException($"Pixel buffer has {pixels.Length} floats; {width}x{height}x3 needs {(long)width * height * 3}.", nameof(pixels));
        Pixels = pixels;
        Width = width;
        Height = height;
    }

    public float[] Pixels { get; }

    public int Width { get; }

    public int Height { get; }

    public void Deconstruct(out float[] pixels, out int width, out int height)
    {
        pixels = Pixels;
        width = Width;
        height = Height;
    }
}
