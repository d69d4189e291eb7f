using System;
using System.Diagnostics;
using System.IO;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.SceneFile;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>
/// The <c>./xprimeray</c> launcher in a copy of the repository layout with a fake <c>dotnet</c> that records its calls:
/// it rebuilds after a source change, not after <c>dotnet test</c> wrote Debug builds (whose .json files under bin/
/// and obj/ are newer than the last Release build), and says in one line when dotnet is missing; by default it
/// publishes a Native AOT build where a C toolchain exists and runs that, and falls back to the JIT build (with one line)
/// without a toolchain, after a failed publish (not retried until a source changes) and for <c>--backend gpu</c>;
/// <c>XPRIMERAY_NATIVE=0</c> always runs the JIT build, <c>XPRIMERAY_NATIVE=1</c> refuses clearly without a linker.
/// </summary>
public class LauncherScriptTests
{
    private sealed class FakeRepo : IDisposable
    {
        private readonly TempDirectory _dir = new();
        public string Root => _dir.Path;
        public string Calls => Path.Combine(Root, "calls.log");
        public string Tools => Path.Combine(Root, "tools");

        public FakeRepo()
        {
            File.Copy(SceneFileTestSupport.RepositoryFile("xprimeray"), Path.Combine(Root, "xprimeray"));
            DateTime old = DateTime.UtcNow.AddHours(-2), built = DateTime.UtcNow.AddHours(-1);
            foreach (string f in new[] { "src/Cli/Program.cs", "src/Cli/Cli.csproj", "scenes/default.json", "Directory.Build.props" }) Write(f, old);
            Write("src/Cli/bin/Release/net10.0/xprimeray.dll", built);
            Write("src/Cli/bin/Release/net10.0/.built-from", built);
            Directory.CreateDirectory(Tools);
            string dotnet = Path.Combine(Tools, "dotnet");
            File.WriteAllText(dotnet, $"#!/bin/sh\necho \"$*\" >> '{Calls}'\n");
            if (!OperatingSystem.IsWindows()) File.SetUnixFileMode(dotnet, UnixFileMode.UserRead | UnixFileMode.UserWrite | UnixFileMode.UserExecute);
        }

        public void Write(string relative, DateTime time)
        {
            string path = Path.Combine(Root, relative);
            Directory.CreateDirectory(Path.GetDirectoryName(path)!);
            File.WriteAllText(path, "x");
            File.SetLastWriteTimeUtc(path, time);
        }

        /// <summary>Runs <c>xprimeray ARGS</c> (default <c>--version</c>) with XPRIMERAY_NATIVE set to <paramref name="mode"/> (null: unset).</summary>
        public (int Code, string StdErr) Run(string path, bool native = false, string? mode = "0", params string[] args)
        {
            var start = new ProcessStartInfo("/bin/bash") { RedirectStandardError = true, RedirectStandardOutput = true, UseShellExecute = false };
            start.ArgumentList.Add(Path.Combine(Root, "xprimeray"));
            foreach (string a in args.Length == 0 ? ["--version"] : args) start.ArgumentList.Add(a);
            start.Environment["PATH"] = path;
            start.Environment.Remove("XPRIMERAY_NATIVE");
            if (native) mode = "1";
            if (mode is not null) start.Environment["XPRIMERAY_NATIVE"] = mode;
            using var p = Process.Start(start)!;
            string err = p.StandardError.ReadToEnd();
            p.StandardOutput.ReadToEnd();
            p.WaitForExit();
            return (p.ExitCode, err);
        }

        public string[] Logged() => File.Exists(Calls) ? File.ReadAllLines(Calls) : [];

        /// <summary>A fake dotnet that "publishes" by leaving an executable recording that it ran, or fails to publish.</summary>
        public void FakePublish(bool succeeds)
        {
            string dotnet = Path.Combine(Tools, "dotnet"), exe = Path.Combine(Root, "src/Cli/bin/native/xprimeray");
            File.WriteAllText(dotnet, $"#!/bin/sh\necho \"$*\" >> '{Calls}'\n" + (succeeds
                ? $"[ \"$1\" = publish ] || exit 0\nmkdir -p '{Path.GetDirectoryName(exe)}'\nprintf '#!/bin/sh\\necho \"native $*\" >> {Calls}\\n' > '{exe}'\nchmod +x '{exe}'\n"
                : "[ \"$1\" = publish ] && exit 1\nexit 0\n"));
        }

        public void Dispose() => _dir.Dispose();
    }

    private static string WithFakeDotnet(FakeRepo repo) => repo.Tools + ":/usr/bin:/bin";

    private static bool HasToolchain => File.Exists("/usr/bin/gcc") || File.Exists("/usr/bin/clang");

    [SkippableFact]
    public void ByDefaultItPublishesTheNativeBuildWhereAToolchainExists()
    {
        Skip.IfNot(File.Exists("/bin/bash") && !OperatingSystem.IsWindows(), "needs bash");
        Skip.IfNot(HasToolchain, "needs a C toolchain on /usr/bin");
        using var repo = new FakeRepo();
        repo.FakePublish(succeeds: true);

        var (code, err) = repo.Run(WithFakeDotnet(repo), mode: null);

        Assert.True(code == 0, err);
        string[] calls = repo.Logged();
        Assert.StartsWith("publish ", calls[0]);
        Assert.Equal("native --version", calls[1]);
    }

    [SkippableFact]
    public void AFailedNativeBuildFallsBackToTheJitBuildOnceUntilASourceChanges()
    {
        Skip.IfNot(File.Exists("/bin/bash") && !OperatingSystem.IsWindows(), "needs bash");
        Skip.IfNot(HasToolchain, "needs a C toolchain on /usr/bin");
        using var repo = new FakeRepo();
        repo.FakePublish(succeeds: false);

        var (code, err) = repo.Run(WithFakeDotnet(repo), mode: null);

        Assert.True(code == 0, err);
        Assert.Contains("the native build failed", err);
        string[] calls = repo.Logged();
        Assert.StartsWith("publish ", calls[0]);
        Assert.EndsWith("xprimeray.dll --version", calls[^1]);

        // No retry while no source changed: straight to the JIT build, silently.
        File.Delete(repo.Calls);
        (code, err) = repo.Run(WithFakeDotnet(repo), mode: null);
        Assert.True(code == 0, err);
        Assert.Equal("", err);
        Assert.EndsWith("xprimeray.dll --version", Assert.Single(repo.Logged()));

        // A source change retries the native build.
        File.Delete(repo.Calls);
        repo.Write("src/Cli/Program.cs", DateTime.UtcNow.AddSeconds(2));
        repo.Run(WithFakeDotnet(repo), mode: null);
        Assert.StartsWith("publish ", repo.Logged()[0]);
    }

    [SkippableFact]
    public void TheGpuBackendRunsTheJitBuild()
    {
        Skip.IfNot(File.Exists("/bin/bash") && !OperatingSystem.IsWindows(), "needs bash");
        using var repo = new FakeRepo();
        repo.FakePublish(succeeds: true);

        var (code, err) = repo.Run(WithFakeDotnet(repo), false, null, "render", "--backend", "gpu");

        Assert.True(code == 0, err);
        Assert.EndsWith("xprimeray.dll render --backend gpu", Assert.Single(repo.Logged()));
    }

    [SkippableFact]
    public void DebugBuildOutputDoesNotTriggerARebuild()
    {
        Skip.IfNot(File.Exists("/bin/bash") && !OperatingSystem.IsWindows(), "needs bash");
        using var repo = new FakeRepo();
        // What `dotnet test` leaves behind: Debug builds with .json files, all newer than the Release stamp.
        repo.Write("src/Cli/bin/Debug/net10.0/xprimeray.deps.json", DateTime.UtcNow);
        repo.Write("src/Cli/obj/project.assets.json", DateTime.UtcNow);
        repo.Write("src/SceneHost/obj/Debug/net8.0/XPrimeRay.SceneHost.json", DateTime.UtcNow);

        var (code, err) = repo.Run(WithFakeDotnet(repo));

        Assert.True(code == 0, err);
        string call = Assert.Single(repo.Logged());
        Assert.EndsWith("xprimeray.dll --version", call);
    }

    [SkippableFact]
    public void ASourceChangeTriggersARebuild()
    {
        Skip.IfNot(File.Exists("/bin/bash") && !OperatingSystem.IsWindows(), "needs bash");
        using var repo = new FakeRepo();
        repo.Write("src/Cli/Program.cs", DateTime.UtcNow);

        var (code, err) = repo.Run(WithFakeDotnet(repo));

        Assert.True(code == 0, err);
        Assert.StartsWith("build ", repo.Logged()[0]);
        Assert.Contains("building the CLI (Release)", err);
    }

    [SkippableFact]
    public void MissingDotnetIsOneLine()
    {
        Skip.IfNot(File.Exists("/bin/bash") && File.Exists("/usr/bin/dirname") && !OperatingSystem.IsWindows(), "needs bash and dirname");
        using var repo = new FakeRepo();
        string bare = Path.Combine(repo.Root, "bare");
        Directory.CreateDirectory(bare);
        File.CreateSymbolicLink(Path.Combine(bare, "dirname"), "/usr/bin/dirname");

        var (code, err) = repo.Run(bare);

        Assert.Equal(127, code);
        Assert.Equal("xprimeray: 'dotnet' is not on PATH; install the .NET 10 SDK (https://dot.net) and try again.\n", err);
    }

    [SkippableFact]
    public void NativeModePublishesAnAotBuildAndRunsIt()
    {
        Skip.IfNot(File.Exists("/bin/bash") && !OperatingSystem.IsWindows(), "needs bash");
        Skip.IfNot(File.Exists("/usr/bin/gcc") || File.Exists("/usr/bin/clang"), "needs a C toolchain on /usr/bin");
        using var repo = new FakeRepo();
        // The fake dotnet "publishes" by leaving an executable that records that it ran.
        string dotnet = Path.Combine(repo.Tools, "dotnet"), exe = Path.Combine(repo.Root, "src/Cli/bin/native/xprimeray");
        File.WriteAllText(dotnet, $"#!/bin/sh\necho \"$*\" >> '{repo.Calls}'\nmkdir -p '{Path.GetDirectoryName(exe)}'\n" +
            $"printf '#!/bin/sh\\necho \"native $*\" >> {repo.Calls}\\n' > '{exe}'\nchmod +x '{exe}'\n");

        var (code, err) = repo.Run(WithFakeDotnet(repo), native: true);

        Assert.True(code == 0, err);
        string[] calls = repo.Logged();
        Assert.StartsWith("publish ", calls[0]);
        Assert.Contains("-p:PublishAot=true", calls[0]);
        Assert.Equal("native --version", calls[1]);
        Assert.Contains("building the native CLI", err);

        // Built and unchanged: the second run starts the executable without publishing again.
        File.Delete(repo.Calls);
        Assert.Equal(0, repo.Run(WithFakeDotnet(repo), native: true).Code);
        Assert.Equal(["native --version"], repo.Logged());
    }

    [SkippableFact]
    public void NativeModeWithoutALinkerSaysWhatToInstall()
    {
        Skip.IfNot(File.Exists("/bin/bash") && File.Exists("/usr/bin/dirname") && !OperatingSystem.IsWindows(), "needs bash and dirname");
        using var repo = new FakeRepo();
        string bare = Path.Combine(repo.Root, "bare");
        Directory.CreateDirectory(bare);
        foreach (string tool in new[] { "dirname", "find", "uname", "grep", "mktemp", "cat", "rm", "touch" })
            if (File.Exists("/usr/bin/" + tool)) File.CreateSymbolicLink(Path.Combine(bare, tool), "/usr/bin/" + tool);
            else if (File.Exists("/bin/" + tool)) File.CreateSymbolicLink(Path.Combine(bare, tool), "/bin/" + tool);

        var (code, err) = repo.Run(repo.Tools + ":" + bare, native: true);

        Assert.Equal(1, code);
        Assert.Contains("needs a C toolchain", err);
        Assert.Empty(repo.Logged());

        // Unset, the same PATH falls back to the JIT build and says why in one line when it builds it.
        repo.Write("src/Cli/Program.cs", DateTime.UtcNow);
        (code, err) = repo.Run(repo.Tools + ":" + bare, mode: null);
        Assert.True(code == 0, err);
        Assert.StartsWith("xprimeray: the native build needs a C toolchain", err);
        Assert.StartsWith("build ", repo.Logged()[0]);
    }
}
