using System;
using System.IO;
using System.Linq;
using XPrimeRay.Cli;
using XPrimeRay.SceneHost.Tests.TestSupport;
using Xunit;

namespace XPrimeRay.SceneHost.Tests.Cli;

/// <summary>The recorded command line reads back as the same tokens in a POSIX shell (/bin/sh is the oracle).</summary>
public class CommandLineTextTests
{
    private static readonly string[] Tokens = ["render", "my scene.json", "-o", "it's.png", "--set", "raymarch.tolerance=1e-9", "", "tab\there", "ünïcode", "$HOME", "a\"b", "*"];

    [SkippableFact]
    public void ShellReadsTheTokensBack()
    {
        Skip.IfNot(File.Exists("/bin/sh"), "no /bin/sh");
        string line = CommandLineText.Of(Tokens.Select(t => (t, t.StartsWith('-'))));
        Assert.StartsWith("xprimeray ", line);
        // eval splits the line as a shell reading a script would; each word comes back NUL-terminated.
        ToolResult r = ExternalTool.Run("/bin/sh", "-c", "eval \"set -- $1\"; shift; for a in \"$@\"; do printf '%s\\0' \"$a\"; done", "sh", line);
        Assert.True(r.ExitCode == 0, r.ToString());
        Assert.Equal(Tokens, r.StdOut.Split('\0')[..^1]);
    }

    [Fact]
    public void SplitOptionsAreLeftOut() =>
        Assert.Equal("xprimeray render s.json -o x.png", CommandLineText.Of(new[] { ("render", false), ("s.json", false), ("--task-index", true), ("2", false), ("-o", true), ("x.png", false), ("--split", true), ("tiles", false) }));
}
