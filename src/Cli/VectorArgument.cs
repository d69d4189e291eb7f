using System.CommandLine.Parsing;
using System.Globalization;
using XPrimeRay.RendererCore.Common;

namespace XPrimeRay.Cli;

/// <summary>Parses "x,y,z" into a <see cref="Double3"/> for options such as --from and --dir.</summary>
internal static class VectorArgument
{
    public static Double3 Parse(ArgumentResult result)
    {
        string text = result.Tokens.Count > 0 ? result.Tokens[0].Value : "";
        string[] parts = text.Split(',');
        var v = new double[3];
        if (parts.Length == 3)
        {
            bool ok = true;
            for (int i = 0; i < 3 && ok; i++)
                ok = double.TryParse(parts[i].Trim(), NumberStyles.Float, CultureInfo.InvariantCulture, out v[i]) && double.IsFinite(v[i]);
            if (ok) return new Double3(v[0], v[1], v[2]);
        }
        result.AddError($"'{text}' is not a vector: write three numbers separated by commas, e.g. 0,1.5,-2.");
        return default;
    }
}
