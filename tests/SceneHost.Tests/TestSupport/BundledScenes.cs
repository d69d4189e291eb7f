using System;
using System.IO;
using System.Linq;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>The scenes/*.json that the test project copies next to the test assembly.</summary>
internal static class BundledScenes
{
    public static string Folder => Path.Combine(AppContext.BaseDirectory, "scenes");

    public static string Scene(string name) => Path.Combine(Folder, name + ".json");

    /// <summary>Scene names (file names without .json), sorted.</summary>
    public static string[] Names() =>
        Directory.GetFiles(Folder, "*.json").Select(Path.GetFileNameWithoutExtension).OrderBy(n => n, StringComparer.Ordinal).ToArray()!;
}
