using System.Collections.Generic;
using System.CommandLine;
using System.CommandLine.Parsing;
using System.Linq;
using System.Text;

namespace XPrimeRay.Cli;

/// <summary>
/// The command line as outputs record it (SceneHost.Rendering.Provenance): <c>xprimeray</c> and the tokens as parsed,
/// quoted for a POSIX shell where needed. The options that only say which part of a split render a process does
/// (<see cref="SplitOptions"/>) are left out, so every part of a split render and the one-machine render of the same
/// command record the same line — and the merged image is byte for byte the one-machine image.
/// </summary>
internal static class CommandLineText
{
    /// <summary>Options (each with one value) that choose a part of a split render rather than what is rendered.</summary>
    public static readonly IReadOnlyList<string> SplitOptions = ["--task-index", "--task-count", "--split"];

    public static string Of(ParseResult parse) => Of(parse.Tokens.Select(t => (t.Value, t.Type == TokenType.Option)));

    public static string Of(IEnumerable<(string Value, bool IsOption)> tokens)
    {
        var sb = new StringBuilder("xprimeray");
        bool skipValue = false;
        foreach (var (value, isOption) in tokens)
        {
            if (skipValue) { skipValue = false; continue; }
            if (isOption && SplitOptions.Contains(value)) { skipValue = true; continue; }
            sb.Append(' ').Append(Quote(value));
        }
        return sb.ToString();
    }

    /// <summary>The token as a POSIX shell reads it back: bare when it holds only safe characters, else in single quotes.</summary>
    public static string Quote(string token)
    {
        if (token.Length > 0 && token.All(c => char.IsAsciiLetterOrDigit(c) || "-_./=,:+@%".Contains(c))) return token;
        return "'" + token.Replace("'", "'\\''") + "'";
    }
}
