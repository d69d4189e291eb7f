using System;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Scene;
using XPrimeRay.SceneHost.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.SceneFile;

/// <summary>
/// Scene text with a '§' marker in front of the token an error must point at: the expected line and column
/// come from plain string scanning, independent of the loader's byte-offset arithmetic.
/// </summary>
internal static class SceneFileTestSupport
{
    public const string Header = "{ \"format\": \"xprimeray-scene/1\",\n";
    public const string VirtualPath = "test.scene.json";

    public static SceneDescription Load(string json, SceneLoadOptions? options = null, string? baseDirectory = null) =>
        SceneFileLoader.LoadFromString(json, VirtualPath, baseDirectory ?? Path.GetTempPath(), options);

    public static SceneFileException Fail(string json, SceneLoadOptions? options = null, string? baseDirectory = null) =>
        Assert.Throws<SceneFileException>(() => Load(json, options, baseDirectory));

    /// <summary>Loads marked text and asserts that exactly one error is reported, at the marker.</summary>
    public static SceneFileError ExpectSingleError(string marked, string jsonPath, string problemFragment, SceneLoadOptions? options = null,
        string? baseDirectory = null)
    {
        (string json, int line, int column) = Unmark(marked);
        SceneFileException e = Fail(json, options, baseDirectory);
        Assert.True(e.Errors.Count == 1, "expected one error, got:\n" + e.Message);
        SceneFileError error = e.Errors[0];
        Assert.Equal((line, column), (error.Line, error.Column));
        Assert.Equal(jsonPath, error.JsonPath);
        Assert.Contains(problemFragment, error.Problem);
        Assert.False(string.IsNullOrWhiteSpace(error.Fix), "every error must say how to fix it");
        Assert.Equal(VirtualPath, error.File);
        Assert.StartsWith($"{VirtualPath}:{line}:{column}: error: ", error.ToString());
        Assert.Contains($" at {jsonPath} — ", error.ToString());
        return error;
    }

    public static (string Json, int Line, int Column) Unmark(string marked)
    {
        int at = marked.IndexOf('§');
        Assert.True(at >= 0, "test text needs a § marker");
        string before = marked[..at];
        int line = before.Count(ch => ch == '\n') + 1;
        int column = at - (before.LastIndexOf('\n') + 1) + 1;
        return (marked.Remove(at, 1), line, column);
    }

    public static string RepositoryFile(string relative)
    {
        for (var dir = new DirectoryInfo(AppContext.BaseDirectory); dir is not null; dir = dir.Parent)
            if (File.Exists(Path.Combine(dir.FullName, "xPRIMEray.slnx")))
                return Path.Combine(dir.FullName, relative);
        throw new InvalidOperationException("Repository root (xPRIMEray.slnx) not found above " + AppContext.BaseDirectory);
    }
}
