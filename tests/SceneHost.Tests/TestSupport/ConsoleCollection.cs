using Xunit;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>Tests that redirect the process-wide Console (through <see cref="CliRunner"/>) run alone, one at a time.</summary>
[CollectionDefinition(Name, DisableParallelization = true)]
public sealed class ConsoleCollection
{
    public const string Name = "Console (in-process CLI)";
}
