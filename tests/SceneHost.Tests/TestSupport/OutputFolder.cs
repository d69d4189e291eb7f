using System;
using System.IO;
using System.Linq;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>
/// A temporary folder holding a scene and pre-existing "output" files with known bytes, to prove that failed runs
/// neither create, overwrite nor leave temporary files behind.
/// </summary>
internal sealed class OutputFolder : IDisposable
{
    private readonly Output.TempDirectory _dir = new();

    public string Path => _dir.Path;

    public string File(string name) => _dir.File(name);

    public string WriteScene(string name, string text)
    {
        string path = File(name);
        System.IO.File.WriteAllText(path, text);
        return path;
    }

    /// <summary>Creates <paramref name="name"/> with recognisable bytes that no renderer output can equal.</summary>
    public string Precreate(string name)
    {
        string path = File(name);
        System.IO.File.WriteAllBytes(path, KnownBytes(name));
        return path;
    }

    public static byte[] KnownBytes(string name) => System.Text.Encoding.ASCII.GetBytes("pre-existing " + name + " — must survive a failed run\n");

    /// <summary>Asserts that the folder holds exactly <paramref name="expected"/> (hidden temporaries included) and that
    /// every pre-created file still has its known bytes.</summary>
    public void AssertOnly(string[] expected, params string[] precreated)
    {
        Assert.Equal(expected.OrderBy(n => n, StringComparer.Ordinal).ToArray(), _dir.Entries());
        foreach (string name in precreated)
            Assert.Equal(KnownBytes(name), System.IO.File.ReadAllBytes(File(name)));
    }

    public void Dispose() => _dir.Dispose();
}
