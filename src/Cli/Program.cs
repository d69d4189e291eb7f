using System.CommandLine;
using System.CommandLine.Invocation;
using XPrimeRay.Cli.Commands;

namespace XPrimeRay.Cli;

/// <summary>Entry point of the <c>xprimeray</c> command.</summary>
internal static class Program
{
    private static int Main(string[] args) => Run(args);

    /// <summary>Parses and runs one command line; tests call this in-process with their own writers.</summary>
    /// <remarks>
    /// A command line that does not parse (a bad vector, a non-number, a missing required option, an unknown option)
    /// is bad input like a bad scene file, so it exits with <see cref="ExitCodes.BadInput"/> rather than
    /// System.CommandLine's 1, which <see cref="ExitCodes"/> reserves for internal errors. The error is printed
    /// without the full help page, which would bury the one line that says what is wrong.
    /// </remarks>
    internal static int Run(string[] args, InvocationConfiguration? configuration = null)
    {
        RootCommand root = BuildRoot();
        ParseResult parse = root.Parse(args);
        if (parse.Errors.Count == 0) return parse.Invoke(configuration);
        if (parse.Action is ParseErrorAction errorAction) errorAction.ShowHelp = false;
        parse.Invoke(configuration);
        string command = parse.CommandResult.Command == root ? "xprimeray" : "xprimeray " + parse.CommandResult.Command.Name;
        (configuration?.Error ?? System.Console.Error).WriteLine($"Run '{command} --help' for usage.");
        return ExitCodes.BadInput;
    }

    /// <summary>The command tree.</summary>
    internal static RootCommand BuildRoot()
    {
        var root = new RootCommand("xPRIMEray — a curved-ray film renderer: light bends through gradient-index fields, the scene stays Euclidean.");
        root.Subcommands.Add(RenderCommand.Create());
        root.Subcommands.Add(TraceCommand.Create());
        root.Subcommands.Add(ProbeCommand.Create());
        root.Subcommands.Add(BenchCommand.Create());
        root.Subcommands.Add(CompareCommand.Create());
        root.Subcommands.Add(ValidateCommand.Create());
        return root;
    }
}
