using System;
using System.CommandLine;
using System.Globalization;
using System.IO;
using System.Linq;
using XPrimeRay.SceneHost;
using XPrimeRay.SceneHost.Output;
using XPrimeRay.SceneHost.Validation;

namespace XPrimeRay.Cli.Commands;

/// <summary><c>xprimeray validate [--suite NAME]… [--report DIR] [--rerun REPORT.json]</c>: the §14.5 harness.</summary>
internal static class ValidateCommand
{
    public static Command Create()
    {
        var suite = new Option<string[]>("--suite") { Description = "Suite to run (repeatable; default all): " + string.Join(", ", ValidationRunner.BuiltIn.Select(s => s.Name)) + "." };
        var report = new Option<string?>("--report") { Description = "Folder for report.json and report.html (created if missing)." };
        var rerun = new Option<string?>("--rerun") { Description = "Rerun the suites of REPORT.json and say whether every result is identical." };
        var command = new Command("validate", "Run the validation harness: each case's oracle, tolerance, measured error, cost and pass/fail.") { suite, report, rerun };
        command.SetAction(parse => ErrorReporting.Run(() =>
        {
            string? reportDir = parse.GetValue(report);
            if (reportDir is not null)
            {
                if (File.Exists(reportDir)) throw new UsageException($"--report '{reportDir}' is a file; give a folder.");
                Directory.CreateDirectory(reportDir);
                OutputPathCheck.EnsureWritable(Path.Combine(reportDir, "report.json"));
            }
            ValidationReport? original = parse.GetValue(rerun) is { } rerunPath ? ReadReport(rerunPath) : null;
            string[] names = original is not null
                ? original.Config.TryGetValue("validate.suites", out string? s) ? s.Split(',', StringSplitOptions.RemoveEmptyEntries) : []
                : parse.GetValue(suite) ?? [];
            return Execute(ValidationRunner.Select(ValidationRunner.BuiltIn, names), reportDir, original, parse.GetValue(rerun));
        }));
        return command;
    }

    /// <summary>Runs <paramref name="suites"/>, writes the report, compares with <paramref name="original"/>; returns the exit code.</summary>
    internal static int Execute(System.Collections.Generic.IReadOnlyList<IValidationSuite> suites, string? reportDir, ValidationReport? original, string? originalPath)
    {
        string commandLine = "xprimeray validate" + string.Concat(suites.Select(x => " --suite " + x.Name));
        ValidationReport result = ValidationRunner.Run(suites, commandLine, PrintSuite);
        if (reportDir is not null)
        {
            AtomicFileWriter.WriteAllBytes(Path.Combine(reportDir, "report.json"), ReportJson.Write(result));
            AtomicFileWriter.WriteAllBytes(Path.Combine(reportDir, "report.html"), System.Text.Encoding.UTF8.GetBytes(ReportHtml.Write(result)));
            Console.WriteLine($"wrote {Path.Combine(reportDir, "report.json")} and report.html");
        }
        var failedCases = result.Cases.Where(c => !c.Passed).ToList();
        foreach (ValidationCase c in failedCases)
            Console.Error.WriteLine(string.Create(CultureInfo.InvariantCulture,
                $"validation failed: {c.Suite}/{c.Name}: measured {c.Measured:G6} exceeds tolerance {c.Tolerance:G3} ({c.Oracle}; {c.Source})"));
        Console.WriteLine($"{result.Cases.Count() - failedCases.Count} passed, {failedCases.Count} failed (configuration {result.ConfigHash})");
        if (original is not null)
        {
            var diffs = ValidationRunner.Differences(original, result);
            if (diffs.Count == 0) Console.WriteLine($"rerun identical: every measured value and image matches {originalPath}");
            else
            {
                Console.WriteLine($"rerun differs from {originalPath} in {diffs.Count} place(s):");
                foreach (string d in diffs) Console.WriteLine("  " + d);
                return ExitCodes.ValidationFailed;
            }
        }
        return failedCases.Count > 0 ? ExitCodes.ValidationFailed : ExitCodes.Ok;
    }

    private static ValidationReport ReadReport(string path)
    {
        if (!File.Exists(path)) throw new UsageException($"report '{path}' does not exist.");
        try { return ReportJson.Read(path); }
        catch (System.Text.Json.JsonException e) { throw new UsageException($"'{path}' is not valid JSON: {e.Message}"); }
        catch (Exception e) when (e is InvalidOperationException or FormatException or System.Collections.Generic.KeyNotFoundException)
        { throw new UsageException($"'{path}' is not a complete validation report: {e.Message}"); }
    }

    private static void PrintSuite(SuiteResult s)
    {
        var inv = CultureInfo.InvariantCulture;
        Console.WriteLine($"suite {s.Suite}");
        foreach (ValidationCase c in s.Cases)
            Console.WriteLine(string.Create(inv, $"  {(c.Passed ? "pass" : "FAIL")}  {c.Name,-28} measured {c.Measured,-11:G4} tolerance {c.Tolerance,-9:G3} {c.Steps,9} steps {c.Milliseconds,8:F1} ms  {c.Oracle}"));
    }
}
