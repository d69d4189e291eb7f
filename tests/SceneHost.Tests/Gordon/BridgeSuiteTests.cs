using System;
using System.Linq;
using XPrimeRay.SceneHost.Validation;
using XPrimeRay.SceneHost.Validation.Suites;
using Xunit;
using Xunit.Abstractions;

namespace XPrimeRay.SceneHost.Tests.Gordon;

public class BridgeSuiteTests(ITestOutputHelper output)
{
    [Fact]
    public void DownwardBridgeCasesPassAndAreRegistered()
    {
        Assert.Contains(ValidationRunner.BuiltIn, s => s.Name == "bridge");
        SuiteResult r = new BridgeSuite().Run();
        foreach (ValidationCase c in r.Cases) output.WriteLine($"{c.Name}: {c.Measured:E3} (tol {c.Tolerance:E1}) {c.Detail}");
        // One case per b and model, plus the 4M/b recovery; each case's own tolerance is justified in the suite.
        Assert.Equal(13, r.Cases.Count);
        Assert.All(r.Cases, c => Assert.True(c.Passed, $"{c.Name}: {c.Measured} > {c.Tolerance} ({c.Detail})"));
        // The isotropic index is exact while the weak one is not: at b = 10 M the weak error is ≥ 100× larger.
        double iso = r.Cases.Single(c => c.Name == "isotropic index b = 10 M").Measured;
        double weak = r.Cases.Single(c => c.Name == "weak-field index b = 10 M").Measured;
        Assert.True(weak > 100 * iso, $"weak {weak} vs isotropic {iso}");
        Assert.Single(r.Plots);
    }
}
