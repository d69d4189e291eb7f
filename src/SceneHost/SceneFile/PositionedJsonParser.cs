using System;
using System.Text;
using System.Text.Json;
using System.Text.RegularExpressions;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Reads JSON (with // and /* */ comments and trailing commas allowed) into a <see cref="JsonNode"/> tree
/// whose nodes carry their line and column.
/// </summary>
internal static class PositionedJsonParser
{
    private static readonly JsonReaderOptions ReaderOptions = new()
    {
        CommentHandling = JsonCommentHandling.Skip,
        AllowTrailingCommas = true,
        MaxDepth = 64,
    };

    private static readonly Regex ReaderPositionSuffix =
        new(@"\s*(Path: \S*)?\s*\|?\s*LineNumber: \d+ \| BytePositionInLine: \d+\.?\s*$", RegexOptions.CultureInvariant);

    /// <summary>Returns null after recording the error when the text is not well-formed JSON.</summary>
    public static JsonNode? Parse(byte[] utf8, SceneDiagnostics diagnostics)
    {
        var map = new LineMap(utf8);
        int start = utf8.Length >= 3 && utf8[0] == 0xEF && utf8[1] == 0xBB && utf8[2] == 0xBF ? 3 : 0;
        var reader = new Utf8JsonReader(utf8.AsSpan(start), isFinalBlock: true, new JsonReaderState(ReaderOptions));
        var container = new OpenContainer();
        try
        {
            if (!reader.Read())
            {
                diagnostics.Error(1, 1, "$", "the file contains no JSON value",
                    "start the file with { \"format\": \"" + SceneFileLoader.SupportedFormat + "\" }");
                return null;
            }
            JsonNode root = ReadValue(ref reader, map, start, "$", diagnostics, container);
            while (reader.Read()) { } // lets the reader reject anything after the root value
            return root;
        }
        catch (JsonException e)
        {
            (int line, int column) = map.FromReaderPosition(e.LineNumber ?? 0, e.BytePositionInLine ?? 0);
            string what = ReaderPositionSuffix.Replace(e.Message, "").TrimEnd('.', ' ');
            diagnostics.Error(line, column, container.Path, "malformed JSON: " + what, HintFor(utf8, map, line, column));
            return null;
        }
    }

    /// <summary>The innermost object or array being read: where a syntax error sits.</summary>
    private sealed class OpenContainer
    {
        public string Path { get; set; } = "$";
    }

    private static JsonNode ReadValue(ref Utf8JsonReader r, LineMap map, int start, string path, SceneDiagnostics diagnostics,
        OpenContainer container)
    {
        (int line, int column) = map.At(r.TokenStartIndex + start);
        switch (r.TokenType)
        {
            case JsonTokenType.StartObject:
            {
                var node = new JsonNode(JsonKind.Object, line, column, path);
                container.Path = path;
                while (r.Read() && r.TokenType == JsonTokenType.PropertyName)
                {
                    string key = r.GetString()!;
                    (int kl, int kc) = map.At(r.TokenStartIndex + start);
                    string childPath = JsonNode.ChildPath(path, key);
                    r.Read();
                    JsonNode value = ReadValue(ref r, map, start, childPath, diagnostics, container);
                    container.Path = path;
                    if (node.Find(key) is { } earlier)
                        diagnostics.Error(kl, kc, childPath, $"duplicate key '{key}' (first written at line {earlier.Line})",
                            "remove one of the two; JSON objects may name a key only once");
                    else
                        node.Members.Add(new JsonMember(key, kl, kc, childPath, value));
                }
                return node;
            }
            case JsonTokenType.StartArray:
            {
                var node = new JsonNode(JsonKind.Array, line, column, path);
                container.Path = path;
                while (r.Read() && r.TokenType != JsonTokenType.EndArray)
                {
                    node.Items.Add(ReadValue(ref r, map, start, JsonNode.ItemPath(path, node.Items.Count), diagnostics, container));
                    container.Path = path;
                }
                return node;
            }
            case JsonTokenType.String:
                return new JsonNode(JsonKind.String, line, column, path) { Text = r.GetString()! };
            case JsonTokenType.Number:
            {
                string text = Encoding.UTF8.GetString(r.ValueSpan);
                double value = r.TryGetDouble(out double d) ? d : double.PositiveInfinity;
                return new JsonNode(JsonKind.Number, line, column, path) { Text = text, Number = value };
            }
            case JsonTokenType.True: return new JsonNode(JsonKind.True, line, column, path);
            case JsonTokenType.False: return new JsonNode(JsonKind.False, line, column, path);
            default: return new JsonNode(JsonKind.Null, line, column, path);
        }
    }

    /// <summary>Guesses the usual cause from the text at the error position.</summary>
    private static string HintFor(byte[] utf8, LineMap map, int line, int column)
    {
        string text = Encoding.UTF8.GetString(utf8);
        string[] lines = text.Split('\n');
        string rest = line - 1 < lines.Length ? SafeSubstring(lines[line - 1], column - 1) : "";
        string restTrim = rest.TrimStart();
        if (restTrim.StartsWith("NaN", StringComparison.Ordinal) || restTrim.StartsWith("Infinity", StringComparison.Ordinal) ||
            restTrim.StartsWith("-Infinity", StringComparison.Ordinal))
            return "JSON has no NaN or Infinity; every number must be finite";
        if (restTrim.StartsWith('\''))
            return "JSON strings and keys use double quotes \"…\", not single quotes";
        if (restTrim.Length > 0 && (char.IsLetter(restTrim[0]) || restTrim[0] == '_'))
            return "keys and text values must be in double quotes, e.g. \"rOuter\": 1";
        if (restTrim.Length == 0 || restTrim.StartsWith('}') || restTrim.StartsWith(']'))
            return "check for a missing comma, value or closing bracket near here";
        return "check for a missing comma, quote or bracket just before this point";
    }

    private static string SafeSubstring(string s, int from) => from >= 0 && from <= s.Length ? s[from..] : "";
}
