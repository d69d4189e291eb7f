using System;
using System.Globalization;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>Parsing of KEY=VALUE values with messages that name the key and what it expects.</summary>
internal static class ValueParsing
{
    public static T Parse<T>(string key, string value, string expected, Func<string, T> parse)
    {
        try { return parse(value); }
        catch (Exception e) when (e is FormatException or ArgumentException or OverflowException)
        {
            throw new UsageException($"'{value}' is not a valid value for {key} ({expected}).");
        }
    }

    public static int Positive(string key, string value, string expected)
    {
        int v = Parse(key, value, expected, s => int.Parse(s, NumberStyles.Integer, CultureInfo.InvariantCulture));
        return v >= 1 ? v : throw new UsageException($"{key} must be at least 1 (got {value}).");
    }

    public static double PositiveReal(string key, string value, string expected)
    {
        double v = Parse(key, value, expected, s => double.Parse(s, NumberStyles.Float, CultureInfo.InvariantCulture));
        return v > 0 && double.IsFinite(v) ? v : throw new UsageException($"{key} must be a positive number (got {value}).");
    }

    public static double Real(string key, string value, string expected) =>
        Parse(key, value, expected, s => double.Parse(s, NumberStyles.Float, CultureInfo.InvariantCulture));

    public static ulong Seed(string key, string value, string expected) =>
        Parse(key, value, expected, s => ulong.Parse(s, NumberStyles.Integer, CultureInfo.InvariantCulture));

    /// <summary>An enum member by name, any case; Enum.Parse would also accept any number ("99") as an undefined member.</summary>
    public static T EnumName<T>(string value) where T : struct, Enum
    {
        foreach (string name in Enum.GetNames<T>())
            if (string.Equals(name, value, StringComparison.OrdinalIgnoreCase)) return Enum.Parse<T>(name);
        throw new FormatException($"'{value}' is not a {typeof(T).Name}.");
    }

    public static (string Key, string Value) Split(string item, string option, string keysHint)
    {
        int eq = item.IndexOf('=');
        if (eq <= 0) throw new UsageException($"{option} '{item}' must look like KEY=VALUE; keys: {keysHint}.");
        return (item[..eq].Trim(), item[(eq + 1)..].Trim());
    }
}
