using System;
using System.IO;
using XPrimeRay.SceneHost.Output;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Output;

public class AtomicFileWriterTests
{
    [Fact]
    public void ExceptionMidWriteLeavesOriginalBytesAndNoTempFile()
    {
        using var dir = new TempDirectory();
        string target = dir.File("image.png");
        byte[] original = { 1, 2, 3, 4, 5 };
        File.WriteAllBytes(target, original);

        var thrown = Assert.Throws<InvalidOperationException>(() => AtomicFileWriter.Write(target, stream =>
        {
            stream.Write(new byte[100_000]); // enough to reach the disk, not just a buffer
            stream.Flush();
            throw new InvalidOperationException("encoder failed");
        }));

        Assert.Equal("encoder failed", thrown.Message);
        Assert.Equal(original, File.ReadAllBytes(target));
        Assert.Equal(new[] { "image.png" }, dir.Entries());
    }

    [Fact]
    public void SuccessfulWriteReplacesTargetAndLeavesNoTempFile()
    {
        using var dir = new TempDirectory();
        string target = dir.File("out.bin");
        File.WriteAllBytes(target, new byte[] { 9, 9, 9, 9, 9, 9, 9, 9 });

        AtomicFileWriter.WriteAllBytes(target, new byte[] { 7, 8 });

        Assert.Equal(new byte[] { 7, 8 }, File.ReadAllBytes(target));
        Assert.Equal(new[] { "out.bin" }, dir.Entries());
    }

    [Fact]
    public void TempFileIsHiddenSiblingOfTarget()
    {
        using var dir = new TempDirectory();
        string target = dir.File("render.pfm");
        string? seen = null;
        AtomicFileWriter.Write(target, stream =>
        {
            seen = Assert.Single(dir.Entries());
            stream.WriteByte(1);
        });

        Assert.NotNull(seen);
        Assert.StartsWith(".render.pfm" + AtomicFileWriter.TempMarker, seen);
    }

    [Fact]
    public void MissingDirectoryGivesOutputExceptionAndCreatesNothing()
    {
        using var dir = new TempDirectory();
        string target = Path.Combine(dir.Path, "no-such-dir", "out.png");

        var ex = Assert.Throws<OutputException>(() => AtomicFileWriter.WriteAllBytes(target, new byte[] { 1 }));

        Assert.Contains(target, ex.Message);
        Assert.Empty(dir.Entries());
    }
}
