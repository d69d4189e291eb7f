using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>
/// Reads the keys of one JSON object against a table of <see cref="SceneFileKeys"/>; reports unknown
/// keys (with the closest known one) as soon as it is opened.
/// </summary>
internal sealed class ObjectReader
{
    private readonly IReadOnlyList<string> _known;
    private readonly string _table;

    private ObjectReader(JsonNode node, string table, string what, SceneDiagnostics d)
    {
        Node = node; What = what; Diagnostics = d; _table = table;
        _known = SceneFileKeys.Tables[table];
        foreach (JsonMember m in node.Members)
            if (!_known.Contains(m.Key)) ReportUnknown(m);
    }

    public JsonNode Node { get; }
    /// <summary>The object as error messages name it, e.g. "the camera" or "a 'sphere' object".</summary>
    public string What { get; }
    public SceneDiagnostics Diagnostics { get; }

    /// <summary>Null (after reporting) when <paramref name="node"/> is not an object; null when absent.</summary>
    public static ObjectReader? Open(JsonNode? node, string table, string what, SceneDiagnostics d)
    {
        if (node is null) return null;
        if (node.Kind != JsonKind.Object)
            return JsonValueReader.TypeErrorRef<ObjectReader>(node, d, $"an object for {what}", "write { \"key\": value, … }");
        return new ObjectReader(node, table, what, d);
    }

    public JsonNode? Get(string key)
    {
        if (!_known.Contains(key))
            throw new InvalidOperationException($"Loader bug: '{key}' is read but missing from key table '{_table}'.");
        return Node.Find(key)?.Value;
    }

    public bool Has(string key) => Get(key) is not null;

    /// <summary>True when <paramref name="key"/> is absent or was read without error, so cross-key checks do not pile onto a reported value.</summary>
    public static bool Usable<T>(ObjectReader? o, string key, T? value) where T : struct => o is null || value.HasValue || !o.Has(key);

    public double? Number(string key, NumberRule rule = NumberRule.Any) =>
        Get(key) is { } n ? JsonValueReader.Number(n, Diagnostics, key, rule) : null;

    public int? Integer(string key, int min, int max = int.MaxValue) =>
        Get(key) is { } n ? JsonValueReader.Integer(n, Diagnostics, key, min, max) : null;

    public ulong? UInt64(string key) => Get(key) is { } n ? JsonValueReader.UInt64(n, Diagnostics, key) : null;

    public string? String(string key) => Get(key) is { } n ? JsonValueReader.String(n, Diagnostics) : null;

    public bool? Bool(string key) => Get(key) is { } n ? JsonValueReader.Bool(n, Diagnostics) : null;

    public Double3? Vec3(string key, NumberRule rule = NumberRule.Any, string example = "[0, 1, 0]") =>
        Get(key) is { } n ? JsonValueReader.Vec3(n, Diagnostics, key, rule, example) : null;

    /// <summary>A vector that must not be zero (a direction or a normal).</summary>
    public Double3? Direction(string key, string example)
    {
        if (Get(key) is not { } n || JsonValueReader.Vec3(n, Diagnostics, key, NumberRule.Any, example) is not { } v) return null;
        if (v.Length() > 1e-12) return v;
        Diagnostics.Error(n, $"{key} is the zero vector and has no direction", $"give a non-zero vector, e.g. {example}");
        return null;
    }

    public Double3? Color(string key) => Get(key) is { } n ? JsonValueReader.Color(n, Diagnostics, key) : null;

    public T? Enum<T>(string key, string what, IReadOnlyList<T> allowed, bool lowerCase = false) where T : struct, System.Enum =>
        Get(key) is { } n ? JsonValueReader.Enum(n, Diagnostics, what, allowed, lowerCase) : null;

    public ObjectReader? Object(string key, string table, string what) => Open(Get(key), table, what, Diagnostics);

    /// <summary>The elements of an array value; null when absent or not an array.</summary>
    public IReadOnlyList<JsonNode>? Array(string key, string example)
    {
        if (Get(key) is not { } n) return null;
        return n.Kind == JsonKind.Array ? n.Items : JsonValueReader.TypeErrorRef<List<JsonNode>>(n, Diagnostics, "an array", $"write {example}");
    }

    /// <summary>Reports at the value of <paramref name="key"/> (or at this object when the key is absent).</summary>
    public void Error(string key, string problem, string fix) => Diagnostics.Error(Get(key) ?? Node, problem, fix);

    /// <summary>Reports at the key itself (a key that should not be there), like an unknown key.</summary>
    public void ErrorAtKey(string key, string problem, string fix)
    {
        JsonMember m = Get(key) is not null ? Node.Find(key)! : throw new InvalidOperationException($"Loader bug: '{key}' is absent.");
        Diagnostics.Error(m.Line, m.Column, m.Path, problem, fix);
    }

    private void ReportUnknown(JsonMember m)
    {
        string? sameButCase = _known.FirstOrDefault(k => string.Equals(k, m.Key, StringComparison.OrdinalIgnoreCase));
        string? close = sameButCase ?? KeySuggester.Closest(m.Key, _known);
        string fix = sameButCase is not null ? $"keys are case-sensitive: did you mean '{sameButCase}'?"
            : close is not null ? $"did you mean '{close}'?"
            : $"known keys here: {string.Join(", ", _known)}";
        Diagnostics.Error(m.Line, m.Column, m.Path, $"unknown key '{m.Key}' in {What}", fix);
    }
}
