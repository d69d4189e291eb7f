using System.Collections.Generic;
using System.Linq;

namespace XPrimeRay.SceneHost.Validation;

/// <summary>Everything a validation run produced, with what is needed to rerun it.</summary>
public sealed record ValidationReport(
    string CommandLine,
    string Version,
    string Runtime,
    string Os,
    IReadOnlyDictionary<string, string> Config,
    string ConfigHash,
    IReadOnlyList<SuiteResult> Suites)
{
    public IEnumerable<ValidationCase> Cases => Suites.SelectMany(s => s.Cases);
    public bool Passed => Cases.All(c => c.Passed);
}
