using System;
using System.CommandLine.Parsing;
using System.Globalization;
using System.Linq;

namespace XPrimeRay.Cli;

/// <summary>
/// Parsers for number and choice options. System.CommandLine's own messages name .NET types
/// ("expected type 'System.Nullable`1[System.Int32]'"); these say what to write instead.
/// </summary>
internal static class ValueArguments
{
    public static int WholeNumber(ArgumentResult result)
    {
        string text = Token(result);
        if (int.TryParse(text, NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture, out int value)) return value;
        result.AddError($"{OptionName(result)}: '{text}' is not a whole number.");
        return default;
    }

    public static ulong Seed(ArgumentResult result)
    {
        string text = Token(result);
        if (ulong.TryParse(text, NumberStyles.None, CultureInfo.InvariantCulture, out ulong value)) return value;
        result.AddError($"{OptionName(result)}: '{text}' is not a seed; write a whole number from 0 to {ulong.MaxValue}.");
        return default;
    }

    public static double FiniteNumber(ArgumentResult result)
    {
        string text = Token(result);
        if (double.TryParse(text, NumberStyles.Float, CultureInfo.InvariantCulture, out double value) && double.IsFinite(value)) return value;
        result.AddError($"{OptionName(result)}: '{text}' is not a finite number.");
        return default;
    }

    /// <summary>An enum member by name, ignoring case (numbers are not accepted: they would bypass the listed names).</summary>
    public static T Choice<T>(ArgumentResult result) where T : struct, Enum
    {
        string text = Token(result);
        string? name = Enum.GetNames<T>().FirstOrDefault(n => string.Equals(n, text, StringComparison.OrdinalIgnoreCase));
        if (name is not null) return Enum.Parse<T>(name);
        result.AddError($"{OptionName(result)}: '{text}' is not one of {string.Join(", ", Enum.GetNames<T>())}.");
        return default;
    }

    private static string Token(ArgumentResult result) => result.Tokens.Count > 0 ? result.Tokens[0].Value : "";

    private static string OptionName(ArgumentResult result) => result.Parent is OptionResult o ? o.Option.Name : result.Argument.Name;
}
