using System;
using System.IO;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class OutputPathCheckTests
{
    [Fact]
    public void WritablePathPassesWithoutCreatingTheTarget()
    {
        using var dir = new TempDirectory();
        OutputPathCheck.EnsureWritable(dir.File("new.png"));
        Assert.Empty(dir.Entries());
    }

    [Fact]
    public void ExistingTargetIsNeitherTruncatedNorModified()
    {
        using var dir = new TempDirectory();
        string target = dir.File("old.png");
        File.WriteAllBytes(target, new byte[] { 1, 2, 3 });
        DateTime before = File.GetLastWriteTimeUtc(target);

        OutputPathCheck.EnsureWritable(target);

        Assert.Equal(new byte[] { 1, 2, 3 }, File.ReadAllBytes(target));
        Assert.Equal(before, File.GetLastWriteTimeUtc(target));
        Assert.Equal(new[] { "old.png" }, dir.Entries());
    }

    [Fact]
    public void MissingDirectoryIsReportedAndNothingIsCreated()
    {
        using var dir = new TempDirectory();
        string missing = Path.Combine(dir.Path, "absent");
        var ex = Assert.Throws<OutputException>(() => OutputPathCheck.EnsureWritable(Path.Combine(missing, "out.png")));
        Assert.Contains("does not exist", ex.Message);
        Assert.Contains(missing, ex.Message);
        Assert.Empty(dir.Entries());
    }

    [Fact]
    public void DirectoryPathIsRejected()
    {
        using var dir = new TempDirectory();
        Directory.CreateDirectory(dir.File("sub"));
        var ex = Assert.Throws<OutputException>(() => OutputPathCheck.EnsureWritable(dir.File("sub")));
        Assert.Contains("is a directory", ex.Message);
        Assert.Equal(new[] { "sub" }, dir.Entries());
        Assert.Empty(Directory.GetFileSystemEntries(dir.File("sub")));
    }

    [Fact]
    public void TrailingSeparatorIsRejectedEvenIfNothingExists()
    {
        using var dir = new TempDirectory();
        var ex = Assert.Throws<OutputException>(() => OutputPathCheck.EnsureWritable(dir.File("later") + Path.DirectorySeparatorChar));
        Assert.Contains("is a directory", ex.Message);
        Assert.Empty(dir.Entries());
    }

    [Fact]
    public void PathBelowARegularFileIsRejectedEvenForRoot()
    {
        // No user, root included, can create an entry inside a regular file, so this needs no permission tricks.
        using var dir = new TempDirectory();
        string file = dir.File("plain.txt");
        File.WriteAllText(file, "x");
        var ex = Assert.Throws<OutputException>(() => OutputPathCheck.EnsureWritable(Path.Combine(file, "deeper", "out.png")));
        Assert.Contains("is a file, not a directory", ex.Message);
        Assert.Contains(file, ex.Message);
        Assert.Equal("x", File.ReadAllText(file));
        Assert.Equal(new[] { "plain.txt" }, dir.Entries());
    }

    [Fact]
    public void EmptyPathIsRejected()
    {
        Assert.Throws<OutputException>(() => OutputPathCheck.EnsureWritable("  "));
    }

    [UnprivilegedUnixFact]
    [System.Runtime.Versioning.UnsupportedOSPlatform("windows")]
    public void ReadOnlyDirectoryIsRejectedAndNothingIsCreated()
    {
        using var dir = new TempDirectory();
        string locked = dir.File("locked");
        Directory.CreateDirectory(locked);
        File.SetUnixFileMode(locked, UnixFileMode.UserRead | UnixFileMode.UserExecute);

        var ex = Assert.Throws<OutputException>(() => OutputPathCheck.EnsureWritable(Path.Combine(locked, "out.png")));

        Assert.Contains("not writable", ex.Message);
        Assert.Empty(Directory.GetFileSystemEntries(locked));
    }
}

/// <summary>
/// Skips where permission bits cannot deny writes: on Windows (no Unix modes) and for privileged
/// processes (root bypasses directory write permission, and CI runs as root).
/// </summary>
public sealed class UnprivilegedUnixFactAttribute : FactAttribute
{
    public UnprivilegedUnixFactAttribute()
    {
        if (OperatingSystem.IsWindows())
            Skip = "Unix permission test";
        else if (Environment.IsPrivilegedProcess)
            Skip = "running as root: permission bits do not stop writes";
    }
}
