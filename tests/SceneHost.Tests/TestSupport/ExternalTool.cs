using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>What one run of an external program printed and returned.</summary>
internal sealed record ToolResult(int ExitCode, string StdOut, string StdErr)
{
    public override string ToString() => $"exit {ExitCode}\n--- stdout ---\n{StdOut}\n--- stderr ---\n{StdErr}";
}

/// <summary>
/// Independent readers installed from Debian packages (openexr's exrheader, ffmpeg, python3-astropy), which check files
/// our writers make. A test that needs one skips, naming the package, when it is missing; under CI (<c>CI=true</c>,
/// where .ci/run installs them) a missing tool fails instead, so CI never passes by skipping.
/// </summary>
internal static class ExternalTool
{
    /// <summary>The full path of <paramref name="name"/> on PATH, or null.</summary>
    public static string? Find(string name) =>
        (Environment.GetEnvironmentVariable("PATH") ?? "").Split(Path.PathSeparator, StringSplitOptions.RemoveEmptyEntries)
            .Select(dir => Path.Combine(dir, name)).FirstOrDefault(File.Exists);

    /// <summary>The path of <paramref name="name"/>, or a skip (a failure under CI) naming the Debian package that holds it.</summary>
    public static string Require(string name, string debianPackage)
    {
        string? path = Find(name);
        if (path is null && Environment.GetEnvironmentVariable("CI") == "true") Assert.Fail($"{name} is required in CI (.ci/run installs {debianPackage})");
        Skip.If(path is null, $"{name} is not installed (apt-get install {debianPackage})");
        return path!;
    }

    /// <summary>A python3 that can import astropy: Debian's (/usr/bin/python3, package python3-astropy) first, since a
    /// python3 earlier on PATH (pyenv, a virtual environment) usually lacks it.</summary>
    public static string RequireAstropy()
    {
        foreach (string candidate in new[] { "/usr/bin/python3", Find("python3") }.OfType<string>().Distinct())
            if (File.Exists(candidate) && Run(candidate, "-c", "import astropy.io.fits, numpy").ExitCode == 0) return candidate;
        if (Environment.GetEnvironmentVariable("CI") == "true") Assert.Fail("python3 with astropy is required in CI (.ci/run installs python3-astropy)");
        Skip.If(true, "python3 cannot import astropy (apt-get install python3-astropy)");
        return "";
    }

    public static ToolResult Run(string exe, params string[] args)
    {
        var psi = new ProcessStartInfo(exe) { RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false };
        foreach (string a in args) psi.ArgumentList.Add(a);
        using var p = Process.Start(psi)!;
        var stderr = p.StandardError.ReadToEndAsync();
        string stdout = p.StandardOutput.ReadToEnd();
        if (!p.WaitForExit(120_000)) { p.Kill(entireProcessTree: true); throw new TimeoutException($"{exe} ran for more than 2 minutes"); }
        return new ToolResult(p.ExitCode, stdout, stderr.Result);
    }
}
