using System;
using System.IO;

namespace XPrimeRay.SceneHost.Tests.Output;

/// <summary>A fresh, empty directory for one test, removed afterwards.</summary>
internal sealed class TempDirectory : IDisposable
{
    public TempDirectory()
    {
        Path = System.IO.Path.Combine(System.IO.Path.GetTempPath(), "xprimeray-io-" + Guid.NewGuid().ToString("N"));
        Directory.CreateDirectory(Path);
    }

    public string Path { get; }

    public string File(string name) => System.IO.Path.Combine(Path, name);

    /// <summary>Names of all entries, hidden ones included, sorted.</summary>
    public string[] Entries()
    {
        string[] names = Directory.GetFileSystemEntries(Path);
        for (int i = 0; i < names.Length; i++)
            names[i] = System.IO.Path.GetFileName(names[i]);
        Array.Sort(names, StringComparer.Ordinal);
        return names;
    }

    public void Dispose()
    {
        try
        {
            foreach (string dir in Directory.GetDirectories(Path, "*", SearchOption.AllDirectories))
                if (!OperatingSystem.IsWindows())
                    System.IO.File.SetUnixFileMode(dir, UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.UserExecute);
            Directory.Delete(Path, recursive: true);
        }
        catch (IOException) { }
        catch (UnauthorizedAccessException) { }
    }
}
