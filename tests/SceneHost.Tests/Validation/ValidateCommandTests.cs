using System;
using System.Diagnostics;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;
using XPrimeRay.Cli.Commands;
using XPrimeRay.SceneHost.Tests.Output;
using XPrimeRay.SceneHost.Tests.TestSupport;
using XPrimeRay.SceneHost.Validation;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Validation;

/// <summary>Runs the built-in validation harness once (through the CLI) and shares its report between the tests.</summary>
public sealed class ValidationRunFixture : IDisposable
{
    public ValidationRunFixture()
    {
        Directory = new TempDirectory();
        Result = CliRunner.Run("validate", "--report", Directory.Path);
        _tampered = new Lazy<(string, CliResult)>(RerunTampered);
    }

    internal TempDirectory Directory { get; }
    internal CliResult Result { get; }
    public string ReportJson => System.IO.Path.Combine(Directory.Path, "report.json");
    public string ReportHtml => System.IO.Path.Combine(Directory.Path, "report.html");

    /// <summary>
    /// The report with its first measured value replaced by 12345 (the tampered case's key), and one full rerun against
    /// it: a rerun runs every suite again (most of the harness's cost), so the two rerun tests share this one. A rerun
    /// lists every case and image that differs, so the one against a report changed in a single value shows both that the
    /// change is caught and that everything else reproduced bit for bit.
    /// </summary>
    internal (string Case, CliResult Rerun) TamperedRerun => _tampered.Value;

    private readonly Lazy<(string, CliResult)> _tampered;

    private (string, CliResult) RerunTampered()
    {
        string tampered = System.IO.Path.Combine(Directory.Path, "tampered", "report.json");
        System.IO.Directory.CreateDirectory(System.IO.Path.GetDirectoryName(tampered)!);
        string text = File.ReadAllText(ReportJson);
        var match = Regex.Match(text, "\"measured\": ([-0-9.eE+]+)");
        File.WriteAllText(tampered, text.Remove(match.Groups[1].Index, match.Groups[1].Length).Insert(match.Groups[1].Index, "12345"));
        ValidationCase changed = XPrimeRay.SceneHost.Validation.ReportJson.Read(tampered).Cases.Single(c => c.Measured == 12345);
        return ($"{changed.Suite}/{changed.Name}", CliRunner.Run("validate", "--rerun", tampered));
    }

    public void Dispose() => Directory.Dispose();
}

[Collection(ConsoleCollection.Name)]
public class ValidateCommandTests : IClassFixture<ValidationRunFixture>
{
    private readonly ValidationRunFixture _run;

    public ValidateCommandTests(ValidationRunFixture run) { _run = run; }

    [Fact]
    public void BuiltInSuitesPassAndWriteBothReports()
    {
        Assert.True(_run.Result.ExitCode == 0, _run.Result.StdOut + _run.Result.StdErr);
        Assert.Matches(new Regex(@"^\d+ passed, 0 failed", RegexOptions.Multiline), _run.Result.StdOut);
        Assert.True(File.Exists(_run.ReportJson));
        Assert.True(File.Exists(_run.ReportHtml));
        ValidationReport report = XPrimeRay.SceneHost.Validation.ReportJson.Read(_run.ReportJson);
        Assert.Equal(new[] { "flat", "grin", "numerical", "relativity", "bridge", "kerr-observers" }, System.Linq.Enumerable.ToArray(System.Linq.Enumerable.Select(report.Suites, s => s.Suite)));
        Assert.Equal(XPrimeRay.RendererCore.Config.EffectiveConfig.ComputeHash(report.Config), report.ConfigHash);
        Assert.Contains("xprimeray validate", report.CommandLine);
    }

    [Fact]
    public void RerunReproducesTheReportBitForBit()
    {
        // Every suite: the one rerun of the whole harness differs from the report only where the report was changed
        // (its measured value, and the pass/fail that value implies), so every other value and every image is identical.
        var (tamperedCase, rerun) = _run.TamperedRerun;
        string[] places = rerun.StdOut.Split('\n').SkipWhile(l => !l.StartsWith("rerun differs", StringComparison.Ordinal)).Skip(1)
            .Where(l => l.StartsWith("  ", StringComparison.Ordinal)).ToArray();
        Assert.True(places.Length > 0, rerun.ToString());
        Assert.All(places, p => Assert.StartsWith($"  {tamperedCase}: ", p));
        // …and the changed case itself reran to the value the untouched report holds, to the bit (both printed "R").
        double original = XPrimeRay.SceneHost.Validation.ReportJson.Read(_run.ReportJson).Cases.Single(c => $"{c.Suite}/{c.Name}" == tamperedCase).Measured;
        Assert.Contains($"  {tamperedCase}: measured 12345 → {original.ToString("R", System.Globalization.CultureInfo.InvariantCulture)}", places);

        // The identical verdict and its exit code, on a rerun of one suite's report (the suites to rerun come from the report).
        using var dir = new TempDirectory();
        CliResult one = CliRunner.Run("validate", "--suite", "numerical", "--report", dir.Path);
        Assert.True(one.ExitCode == 0, one.ToString());
        CliResult again = CliRunner.Run("validate", "--rerun", System.IO.Path.Combine(dir.Path, "report.json"));
        Assert.True(again.ExitCode == 0, again.StdOut + again.StdErr);
        Assert.Contains("rerun identical", again.StdOut);
    }

    [Fact]
    public void RerunAgainstATamperedReportSaysWhatDiffers()
    {
        // The first measured value was changed: the rerun must notice and name the case.
        var (tamperedCase, rerun) = _run.TamperedRerun;
        Assert.Equal(5, rerun.ExitCode);
        Assert.Contains("rerun differs", rerun.StdOut);
        Assert.Contains($"{tamperedCase}: measured 12345", rerun.StdOut);
    }

    private sealed class BrokenSuite : IValidationSuite
    {
        public string Name => "broken";
        public string Description => "an oracle that is deliberately wrong";
        // The "oracle" claims π = 3: the measured error of Math.PI against it is 0.14, far above the tolerance.
        public SuiteResult Run() => new(Name, [new ValidationCase(Name, "wrong-oracle", "|π − 3|", "a deliberately broken oracle", 1e-9, Math.Abs(Math.PI - 3), 0, 0, "")], [], []);
    }

    [Fact]
    public void ABrokenOracleFailsWithAReadableMessage()
    {
        var stdout = new StringWriter();
        var stderr = new StringWriter();
        TextWriter oldOut = Console.Out, oldErr = Console.Error;
        int code;
        try
        {
            Console.SetOut(stdout);
            Console.SetError(stderr);
            code = ValidateCommand.Execute([new BrokenSuite()], null, null, null);
        }
        finally { Console.SetOut(oldOut); Console.SetError(oldErr); }
        Assert.Equal(5, code);
        Assert.Contains("validation failed: broken/wrong-oracle: measured 0.141593 exceeds tolerance 1E-09", stderr.ToString());
        Assert.Contains("0 passed, 1 failed", stdout.ToString());
    }

    [Fact]
    public void UnknownSuiteIsABadInput()
    {
        CliResult r = CliRunner.Run("validate", "--suite", "nope");
        Assert.Equal(2, r.ExitCode);
        Assert.Contains("unknown suite 'nope'; suites: flat, grin, numerical, relativity, bridge, kerr-observers", r.StdErr);
    }

    [SkippableFact]
    public void HtmlReportLoadsInHeadlessChromiumWithEveryImageAndPlot()
    {
        string? chromium = FindChromium();
        // CI installs Debian's chromium (.ci/run); elsewhere a missing browser is reported as a skip, not a pass.
        if (chromium is null && Environment.GetEnvironmentVariable("CI") == "true") Assert.Fail("chromium is required in CI (.ci/run installs it)");
        Skip.If(chromium is null, "chromium is not installed (apt-get install chromium)");
        using var profile = new TempDirectory();
        var psi = new ProcessStartInfo(chromium!)
        {
            RedirectStandardOutput = true, RedirectStandardError = true, UseShellExecute = false,
        };
        foreach (string a in new[] { "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
                     "--disable-component-update", "--disable-sync", $"--user-data-dir={profile.Path}", "--virtual-time-budget=5000", "--dump-dom",
                     new Uri(_run.ReportHtml).AbsoluteUri })
            psi.ArgumentList.Add(a);
        using Process p = Process.Start(psi)!;
        string dom = p.StandardOutput.ReadToEnd();
        p.WaitForExit(60_000);
        // The page's own load check counts decoded images and plots with curves; the DOM after load carries its verdict.
        Assert.Contains("data-status=\"ready\"", dom);
        Assert.Matches(@"images (\d+)/\1, plots (\d+)/\2", dom);
        Assert.Contains("images 3/3, plots 13/13", dom);
    }

    private static string? FindChromium()
    {
        foreach (string c in new[] { "/usr/bin/chromium", "/usr/bin/chromium-browser", "/usr/bin/google-chrome" })
            if (File.Exists(c)) return c;
        return null;
    }
}
