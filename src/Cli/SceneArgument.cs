using System.IO;
using XPrimeRay.SceneHost;

namespace XPrimeRay.Cli;

/// <summary>The scene file named on the command line.</summary>
internal static class SceneArgument
{
    /// <summary>Throws <see cref="UsageException"/> unless <paramref name="path"/> names an existing file; a relative path's
    /// message also says where it was looked for, since the current folder is often not the one the user thinks of.</summary>
    public static string RequireExisting(string path)
    {
        if (File.Exists(path)) return path;
        string full = Path.GetFullPath(path);
        string where = full == path ? "" : $" (looked for '{full}')";
        if (Directory.Exists(path)) throw new UsageException($"'{path}' is a folder, not a scene file{where}.");
        throw new UsageException($"scene file '{path}' does not exist{where}.");
    }
}
