using System;
using System.Text.Json;

namespace XPrimeRay.SceneHost.Meshes;

/// <summary>
/// Strict typed reads of glTF JSON for <see cref="GltfFastReader"/>: anything absent takes the glTF default, and anything
/// present but not of the expected shape declines the fast path (<see cref="Declined"/>), so SharpGLTF reads the file
/// and reports what is wrong with it.
/// </summary>
internal static class GltfJson
{
    /// <summary>The fast path does not read this file; the caller falls back to SharpGLTF.</summary>
    internal sealed class Declined(string reason) : Exception(reason);

    public static Declined Decline(string reason) => new(reason);

    /// <summary>The items of array <paramref name="name"/> of <paramref name="obj"/>, none when it is absent.</summary>
    public static JsonElement[] Items(JsonElement obj, string name)
    {
        if (!obj.TryGetProperty(name, out JsonElement a)) return [];
        if (a.ValueKind != JsonValueKind.Array) throw Decline($"'{name}' is not an array");
        var result = new JsonElement[a.GetArrayLength()];
        int i = 0;
        foreach (JsonElement x in a.EnumerateArray()) result[i++] = x;
        return result;
    }

    public static bool Has(JsonElement obj, string name) => obj.TryGetProperty(name, out _);

    /// <summary>An object element (of an array the caller enumerates).</summary>
    public static JsonElement Object(JsonElement e, string what) =>
        e.ValueKind == JsonValueKind.Object ? e : throw Decline($"{what} is not an object");

    /// <summary>A non-negative integer property, or <paramref name="absent"/> when it is missing.</summary>
    public static long Integer(JsonElement obj, string name, long absent)
    {
        if (!obj.TryGetProperty(name, out JsonElement v)) return absent;
        return v.ValueKind == JsonValueKind.Number && v.TryGetInt64(out long n) && n >= 0 ? n : throw Decline($"'{name}' is not a non-negative integer");
    }

    /// <summary>An index into an array of <paramref name="count"/> items, or −1 when the property is missing.</summary>
    public static int Index(JsonElement obj, string name, int count)
    {
        long i = Integer(obj, name, -1);
        if (i >= count) throw Decline($"'{name}' {i} is out of range");
        return (int)i;
    }

    /// <summary>A string property, or null when missing.</summary>
    public static string? String(JsonElement obj, string name)
    {
        if (!obj.TryGetProperty(name, out JsonElement v)) return null;
        return v.ValueKind == JsonValueKind.String ? v.GetString() : throw Decline($"'{name}' is not a string");
    }

    /// <summary>
    /// Exactly <paramref name="length"/> numbers parsed as float the way SharpGLTF parses them (Utf8JsonReader.GetSingle),
    /// or null when the property is missing.
    /// </summary>
    public static float[]? Floats(JsonElement obj, string name, int length)
    {
        if (!obj.TryGetProperty(name, out JsonElement a)) return null;
        if (a.ValueKind != JsonValueKind.Array || a.GetArrayLength() != length) throw Decline($"'{name}' is not {length} numbers");
        float[] result = new float[length];
        int i = 0;
        foreach (JsonElement x in a.EnumerateArray())
            result[i++] = x.ValueKind == JsonValueKind.Number && x.TryGetSingle(out float f) ? f : throw Decline($"'{name}' holds a non-number");
        return result;
    }

    /// <summary>An array of indices, each into an array of <paramref name="count"/> items.</summary>
    public static int[] Indices(JsonElement obj, string name, int count)
    {
        JsonElement[] items = Items(obj, name);
        int[] result = new int[items.Length];
        int i = 0;
        foreach (JsonElement x in items)
            result[i++] = x.ValueKind == JsonValueKind.Number && x.TryGetInt32(out int k) && k >= 0 && k < count ? k : throw Decline($"'{name}' holds a bad index");
        return result;
    }
}
