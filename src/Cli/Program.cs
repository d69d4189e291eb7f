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
        // --backend gpu: kernels on CUDA when present, else on ILGPU's CPU accelerator, announced once on the stderr of the
        // moment (registration happens once per process, so no writer of one particular run is captured).
        XPrimeRay.GpuBackend.GpuBackendRegistration.Register(notice => System.Console.Error.WriteLine(notice));
        RootCommand root = BuildRoot(args.Length > 0 ? args[0] : null);
        ParseResult parse = root.Parse(args);
        if (parse.Errors.Count == 0) return parse.Invoke(configuration);
        if (parse.Action is ParseErrorAction errorAction) errorAction.ShowHelp = false;
        parse.Invoke(configuration);
        // The whole path of a nested command (farm slurm), so the hint names a command that exists.
        var names = new System.Collections.Generic.List<string>();
        for (var r = parse.CommandResult; r is not null && r.Command != root; r = r.Parent as System.CommandLine.Parsing.CommandResult) names.Insert(0, r.Command.Name);
        string command = string.Join(" ", ["xprimeray", .. names]);
        (configuration?.Error ?? System.Console.Error).WriteLine($"Run '{command} --help' for usage.");
        return ExitCodes.BadInput;
    }

    private static readonly (string Name, System.Func<Command> Create)[] Commands =
    [
        ("render", RenderCommand.Create), ("trace", TraceCommand.Create), ("probe", ProbeCommand.Create),
        ("bench", BenchCommand.Create), ("compare", CompareCommand.Create), ("validate", ValidateCommand.Create),
        ("merge", MergeCommand.Create), ("farm", FarmCommand.Create), ("sweep", SweepCommand.Create),
    ];

    /// <summary>
    /// The command tree; with <paramref name="only"/> naming a command, just that one under the root. Building a command
    /// compiles what its options need (trace's come from the metric parameter declarations), and the CLI runs without
    /// tiered compilation, so a render need not pay for the other commands at start-up.
    /// </summary>
    internal static RootCommand BuildRoot(string? only = null)
    {
        var root = new RootCommand("xPRIMEray — a curved-ray film renderer: light bends through gradient-index fields, the scene stays Euclidean.");
        bool known = System.Array.Exists(Commands, c => c.Name == only);
        foreach ((string name, System.Func<Command> create) in Commands)
            if (!known || name == only) root.Subcommands.Add(create());
        return root;
    }
}
