using System.Collections.Generic;
using System.Linq;

namespace XPrimeRay.SceneHost.Farm;

/// <summary>POSIX shell quoting for the job scripts: plain words stay as they are, anything else goes in single quotes.</summary>
public static class ShellQuote
{
    public static string Word(string text) =>
        text.Length > 0 && text.All(c => char.IsAsciiLetterOrDigit(c) || "_-./=:,+@%".Contains(c)) ? text : "'" + text.Replace("'", "'\\''") + "'";

    public static string Line(IEnumerable<string> words) => string.Join(" ", words.Select(Word));
}
