using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using System.Text.RegularExpressions;

namespace XPrimeRay.GodotAdapter.Tests.NodeReference;

/// <summary>One public member of an addon script as its source declares it: the XML doc and, for an export, the initializer.</summary>
/// <param name="Unit">The doc's &lt;value&gt;: the unit of a number (null when the doc has none).</param>
/// <param name="Initializer">The expression after '=' (null: none, so the type's default).</param>
internal sealed record ScriptMember(string Name, bool Export, string Summary, string? Unit, string? Initializer, int Line);

/// <summary>
/// An addon script (godot/addons/xprimeray/*.cs) read as text: what reflection cannot give without the engine — the doc
/// comments, and the property initializers that run only in a constructor, which needs the native engine. The
/// grammar is the scripts' own one-line declarations; a declaration it does not recognise fails the reference test
/// (which compares the members found here with those reflection finds) rather than going missing from the page.
/// </summary>
internal sealed record AddonScript(string File, string ClassName, string BaseName, string Summary, IReadOnlyList<ScriptMember> Members)
{
    private static readonly Regex ClassDeclaration = new(@"^public (?:partial |sealed |static )*class (?<name>\w+)\s*:\s*(?<base>\w+)");
    private static readonly Regex ExportProperty = new(
        @"^\[Export(?:\(.*\))?\]\s*public\s+[\w?.<>]+\s+(?<name>\w+)\s*\{\s*get;\s*set;\s*\}(?:\s*=\s*(?<init>.+?);)?$");
    private static readonly Regex PublicMember = new(@"^public\s+(?!override\b)(?:static\s+|const\s+|readonly\s+)*[\w?.<>\[\]]+\s+(?<name>\w+)\s*(?:[({=;]|=>)");
    private static readonly Regex AttributeLine = new(@"^\[[^\]]*\]$");

    /// <summary>The folder of the addon inside the repository.</summary>
    public const string Folder = "godot/addons/xprimeray";

    public static IReadOnlyList<AddonScript> All() =>
        Directory.GetFiles(Repository.File(Folder), "*.cs").OrderBy(f => f, StringComparer.Ordinal).Select(Parse).ToArray();

    public static AddonScript Parse(string path)
    {
        string file = $"{Folder}/{Path.GetFileName(path)}";
        string[] lines = System.IO.File.ReadAllLines(path);
        var doc = new List<string>();
        var members = new List<ScriptMember>();
        string? className = null, baseName = null, classSummary = null;
        for (int i = 0; i < lines.Length; i++)
        {
            string t = lines[i].Trim();
            if (t.StartsWith("///", StringComparison.Ordinal)) { doc.Add(t[3..].Trim()); continue; }
            // Plain comments and attribute lines ([Tool], [GlobalClass], [ExportGroup(…)]) sit between a doc and its member.
            if (t.StartsWith("//", StringComparison.Ordinal) || AttributeLine.IsMatch(t)) continue;
            string text = string.Join(" ", doc);
            doc.Clear();
            if (className is null && ClassDeclaration.Match(t) is { Success: true } c)
            {
                (className, baseName, classSummary) = (c.Groups["name"].Value, c.Groups["base"].Value, Tag(text, "summary") ?? "");
            }
            else if (className is not null && ExportProperty.Match(t) is { Success: true } e)
            {
                string? init = e.Groups["init"].Success ? e.Groups["init"].Value.Trim() : null;
                members.Add(new ScriptMember(e.Groups["name"].Value, true, Tag(text, "summary") ?? "", Tag(text, "value"), init, i + 1));
            }
            else if (className is not null && PublicMember.Match(t) is { Success: true } m)
            {
                members.Add(new ScriptMember(m.Groups["name"].Value, false, Tag(text, "summary") ?? "", Tag(text, "value"), null, i + 1));
            }
        }
        if (className is null || baseName is null) throw new InvalidOperationException($"{file}: no 'public partial class Name : Base' line");
        return new AddonScript(file, className, baseName, classSummary!, members);
    }

    public IEnumerable<ScriptMember> Exports => Members.Where(m => m.Export);

    /// <summary>The text of one XML doc element, whitespace collapsed; null when absent.</summary>
    private static string? Tag(string doc, string tag)
    {
        Match m = Regex.Match(doc, $@"<{tag}>(?<t>.*?)</{tag}>", RegexOptions.Singleline);
        return m.Success ? Regex.Replace(m.Groups["t"].Value, @"\s+", " ").Trim() : null;
    }
}
