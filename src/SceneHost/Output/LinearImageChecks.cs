using System;

namespace XPrimeRay.SceneHost.Output;

/// <summary>Argument checks shared by the float-image writers.</summary>
internal static class LinearImageChecks
{
    public static void RequireRgb(int length, int width, int height)
    {
        if (width <= 0 || height <= 0)
            throw new ArgumentException($"Image dimensions must be positive, got {width}x{height}.");
        if (length != (long)width * height * 3)
            throw new ArgumentException($"Linear RGB buffer has {length} floats; {width}x{height}x3 needs {(long)width * height * 3}.");
    }
}
