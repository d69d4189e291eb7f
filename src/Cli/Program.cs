using System.CommandLine;
using XPrimeRay.Cli.Commands;

namespace XPrimeRay.Cli;

/// <summary>Entry point of the <c>xprimeray</c> command.</summary>
internal static class Program
{
    private static int Main(string[] args) => BuildRoot().Parse(args).Invoke();

    /// <summary>The command tree; tests invoke it in-process.</summary>
    internal static RootCommand BuildRoot()
    {
        var root = new RootCommand("xPRIMEray — a curved-ray film renderer: light bends through gradient-index fields, the scene stays Euclidean.");
        root.Subcommands.Add(RenderCommand.Create());
        root.Subcommands.Add(TraceCommand.Create());
        root.Subcommands.Add(ProbeCommand.Create());
        root.Subcommands.Add(BenchCommand.Create());
        root.Subcommands.Add(CompareCommand.Create());
        return root;
    }
}
