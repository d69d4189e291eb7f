using System;
using System.Globalization;
using System.IO;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>
/// Where part I of N of the render whose final PNG is <c>STEM.png</c> goes: <c>STEM.partIIIIofNNNN.json</c> (the manifest)
/// and <c>STEM.partIIIIofNNNN.xpart</c> (the data), beside the PNG's path.
/// </summary>
public readonly record struct PartPaths(string Manifest, string Data)
{
    public static PartPaths For(string outputPng, int index, int count)
    {
        string stem = outputPng.EndsWith(".png", StringComparison.OrdinalIgnoreCase) ? outputPng[..^4] : outputPng;
        string name = string.Create(CultureInfo.InvariantCulture, $"{stem}.part{index:D4}of{count:D4}");
        return new PartPaths(name + ".json", name + PartFile.Extension);
    }

    /// <summary>The manifest of a path given to the merge: the manifest itself, or the part file beside it.</summary>
    public static string ManifestOf(string path) =>
        path.EndsWith(PartFile.Extension, StringComparison.OrdinalIgnoreCase) ? path[..^PartFile.Extension.Length] + ".json" : path;

    /// <summary>The manifest of part <paramref name="index"/> that sits beside <paramref name="sibling"/>, part of the same render.</summary>
    public static string Sibling(string sibling, int index, int count)
    {
        string name = Path.GetFileName(sibling);
        int at = name.LastIndexOf(".part", StringComparison.Ordinal);
        string stem = at > 0 ? name[..at] : Path.GetFileNameWithoutExtension(name);
        return Path.Combine(Path.GetDirectoryName(sibling) ?? "", string.Create(CultureInfo.InvariantCulture, $"{stem}.part{index:D4}of{count:D4}.json"));
    }
}
