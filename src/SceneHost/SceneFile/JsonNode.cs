using System.Collections.Generic;

namespace XPrimeRay.SceneHost.SceneFile;

internal enum JsonKind : byte { Object, Array, String, Number, True, False, Null }

/// <summary>One key of a JSON object, with where the key itself was written.</summary>
internal sealed record JsonMember(string Key, int Line, int Column, string Path, JsonNode Value);

/// <summary>
/// A parsed JSON value that remembers where it was written, which <c>JsonDocument</c> does not, so that
/// semantic errors can point at the offending value.
/// </summary>
internal sealed class JsonNode
{
    public JsonNode(JsonKind kind, int line, int column, string path)
    {
        Kind = kind; Line = line; Column = column; Path = path;
    }

    public JsonKind Kind { get; }
    public int Line { get; }
    public int Column { get; }
    public string Path { get; }
    /// <summary>String value, or the number exactly as written.</summary>
    public string Text { get; init; } = "";
    /// <summary>Number value; not finite when the literal overflows a double.</summary>
    public double Number { get; init; }
    public List<JsonMember> Members { get; } = [];
    public List<JsonNode> Items { get; } = [];

    public JsonMember? Find(string key)
    {
        foreach (JsonMember m in Members)
            if (m.Key == key) return m;
        return null;
    }

    /// <summary>How this value reads in an error message: "a string", "the number 3", …</summary>
    public string Describe() => Kind switch
    {
        JsonKind.Object => "an object",
        JsonKind.Array => $"an array of {Items.Count} element{(Items.Count == 1 ? "" : "s")}",
        JsonKind.String => $"the string \"{Text}\"",
        JsonKind.Number => $"the number {Text}",
        JsonKind.True => "true",
        JsonKind.False => "false",
        _ => "null",
    };

    public static string ChildPath(string parent, string key)
    {
        bool plain = key.Length > 0 && (char.IsLetter(key[0]) || key[0] == '_' || key[0] == '$');
        foreach (char ch in key)
            if (!(char.IsLetterOrDigit(ch) || ch == '_' || ch == '$')) plain = false;
        return plain ? $"{parent}.{key}" : $"{parent}['{key.Replace("'", "\\'")}']";
    }

    public static string ItemPath(string parent, int index) => $"{parent}[{index}]";
}
