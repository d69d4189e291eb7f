using System;
using System.IO;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// Early checks on output paths, so that a path that cannot be written fails before a long render
/// instead of after it. Never creates, truncates or modifies the target.
/// </summary>
public static class OutputPathCheck
{
    /// <summary>
    /// Throws <see cref="OutputException"/> unless a file can be (re)placed at <paramref name="path"/>:
    /// the path names a file (not a directory), its directory exists, and a file can be created in it.
    /// </summary>
    /// <remarks>
    /// Writability is tested by really creating (and at once deleting) a hidden probe file next to the target,
    /// since permission bits alone lie about ACLs, read-only mounts and root. The target itself is never opened.
    /// </remarks>
    public static void EnsureWritable(string path)
    {
        string full = FullPath(path);
        if (Directory.Exists(full) || EndsInSeparator(path))
            throw new OutputException($"Output path '{full}' is a directory; give a file name.");

        string directory = Path.GetDirectoryName(full) ?? throw new OutputException($"Output path '{full}' has no directory.");
        if (!Directory.Exists(directory))
            throw new OutputException(DescribeMissingDirectory(full, directory));

        if (OperatingSystem.IsWindows() && File.Exists(full) && (File.GetAttributes(full) & FileAttributes.ReadOnly) != 0)
            throw new OutputException($"Output file '{full}' exists and is read-only.");

        ProbeDirectory(full, directory);
    }

    /// <summary>Resolves <paramref name="path"/> to an absolute path, turning malformed paths into <see cref="OutputException"/>.</summary>
    internal static string FullPath(string path)
    {
        if (string.IsNullOrWhiteSpace(path))
            throw new OutputException("Output path is empty.");
        try
        {
            return Path.GetFullPath(path);
        }
        catch (Exception ex) when (ex is ArgumentException or NotSupportedException or PathTooLongException)
        {
            throw new OutputException($"Output path '{path}' is not a valid path: {ex.Message}", ex);
        }
    }

    private static bool EndsInSeparator(string path) =>
        path.EndsWith(Path.DirectorySeparatorChar) || path.EndsWith(Path.AltDirectorySeparatorChar);

    private static string DescribeMissingDirectory(string full, string directory)
    {
        // Name the first ancestor that is a regular file: "x/y is a file" is far clearer than "x/y/z is missing".
        for (string? ancestor = directory; ancestor != null; ancestor = Path.GetDirectoryName(ancestor))
        {
            if (File.Exists(ancestor))
                return $"Cannot write output file '{full}': '{ancestor}' is a file, not a directory.";
            if (Directory.Exists(ancestor))
                break;
        }
        return $"Cannot write output file '{full}': directory '{directory}' does not exist.";
    }

    private static void ProbeDirectory(string full, string directory)
    {
        string probe = Path.Combine(directory, "." + Path.GetFileName(full) + ".probe-" + Guid.NewGuid().ToString("N").Substring(0, 12));
        try
        {
            using var stream = new FileStream(probe, FileMode.CreateNew, FileAccess.Write, FileShare.None, 1, FileOptions.DeleteOnClose);
        }
        catch (Exception ex) when (ex is IOException or UnauthorizedAccessException)
        {
            throw new OutputException($"Cannot write output file '{full}': directory '{directory}' is not writable ({ex.Message}).", ex);
        }
        finally
        {
            // DeleteOnClose normally removes it; this covers platforms where the option is only advisory.
            try { if (File.Exists(probe)) File.Delete(probe); } catch (IOException) { } catch (UnauthorizedAccessException) { }
        }
    }
}
