using System;

namespace XPrimeRay.SceneHost.Images;

/// <summary>An input image could not be read or decoded. The message names the path and the reason.</summary>
public sealed class ImageLoadException : Exception
{
    public ImageLoadException(string path, string reason, Exception? inner = null)
        : base($"Cannot load image '{path}': {reason}", inner)
    {
        Path = path;
        Reason = reason;
    }

    /// <summary>The path as given by the caller.</summary>
    public string Path { get; }

    /// <summary>Why loading failed, without the path.</summary>
    public string Reason { get; }
}
