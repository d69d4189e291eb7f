using System;
using System.IO;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary><c>render -o</c> onto standard output, devices and misnamed files, through the command line.</summary>
[Collection(ConsoleCollection.Name)]
public class CliOutputTargetTests
{
    private const int BadInput = 2, OutputError = 3;

    [Fact]
    public void DashStreamsThePngToStandardOutput()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);

        var (code, stdout, stderr) = CliProcess.RunToEnd(dir.Path, "render", scene, "-o", "-");
        CliResult file = CliRunner.Run("render", scene, "-o", dir.File("file.png"), "-q");

        Assert.True(code == 0, stderr);
        Assert.Equal(0, file.ExitCode);
        // The same render to a file: byte for byte the same PNG (renders are deterministic, see DeterminismTests) but for
        // the recorded command line, which names a different output.
        Assert.Equal(PngText.ChunksBesidesCommandLine(File.ReadAllBytes(dir.File("file.png"))), PngText.ChunksBesidesCommandLine(stdout));
        Assert.Contains("wrote standard output", stderr);
        dir.AssertOnly(["scene.json", "file.png"]);
    }

    [SkippableFact]
    public void DeviceIsRefusedBeforeRendering()
    {
        Skip.IfNot(File.Exists("/dev/null") && !OperatingSystem.IsWindows(), "no /dev/null");
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.png"), "--stats", "/dev/null");

        Assert.True(r.ExitCode == OutputError, r.ToString());
        Assert.StartsWith("error: Output path '/dev/null' is a character device, not a regular file", r.StdErr);
        Assert.DoesNotContain("rendered", r.StdErr);
        Assert.Equal(Files.FileKind.CharacterDevice, Files.FileKinds.Of("/dev/null"));
        dir.AssertOnly(["scene.json"]);
    }

    [SkippableFact]
    public void FifoIsRefusedAndLeftAFifo()
    {
        Skip.If(OperatingSystem.IsWindows(), "no FIFOs on Windows");
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);
        string fifo = Output.OutputTargetTests.MakeFifo(dir.File("pipe.png"));

        CliResult r = CliRunner.Run("render", scene, "-o", fifo);

        Assert.True(r.ExitCode == OutputError, r.ToString());
        Assert.Contains("is a FIFO (named pipe), not a regular file", r.StdErr);
        Assert.Equal(Files.FileKind.Fifo, Files.FileKinds.Of(fifo));
        dir.AssertOnly(["scene.json", "pipe.png"]);
    }

    [Fact]
    public void JpegNameIsRefusedInsteadOfGettingPngBytes()
    {
        using var dir = new OutputFolder();
        string scene = dir.WriteScene("scene.json", SmallScene.Text);

        CliResult r = CliRunner.Run("render", scene, "-o", dir.File("out.jpg"));

        Assert.True(r.ExitCode == BadInput, r.ToString());
        Assert.StartsWith($"error: --output '{dir.File("out.jpg")}' must end in .png", r.StdErr);
        dir.AssertOnly(["scene.json"]);
    }
}
