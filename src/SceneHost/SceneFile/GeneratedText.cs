using System;
using System.Globalization;
using System.Text.Encodings.Web;
using System.Text.Json;

namespace XPrimeRay.SceneHost.SceneFile;

/// <summary>Spelling shared by the writers of generated file parts (<see cref="MetricSchemaWriter"/>, <see cref="MetricDocWriter"/>).</summary>
internal static class GeneratedText
{
    private static readonly JsonSerializerOptions Relaxed = new() { Encoder = JavaScriptEncoder.UnsafeRelaxedJsonEscaping };

    /// <summary>The command that rewrites every generated part; stale-file failures print it.</summary>
    public const string RefreshCommand = "XPRIMERAY_UPDATE_GENERATED=1 dotnet test tests/SceneHost.Tests --filter FullyQualifiedName~GeneratedFiles";

    /// <summary>Shortest round-trip digits with a plain exponent: 1e-8, 0.5, 20000.</summary>
    public static string Number(double value)
    {
        string r = value.ToString("R", CultureInfo.InvariantCulture);
        int e = r.IndexOf('E');
        if (e < 0) return r;
        int exponent = int.Parse(r[(e + 1)..], NumberStyles.AllowLeadingSign, CultureInfo.InvariantCulture);
        return $"{r[..e]}e{exponent.ToString(CultureInfo.InvariantCulture)}";
    }

    /// <summary>A JSON string literal that keeps non-ASCII letters (ρ, ≤) readable.</summary>
    public static string JsonString(string text) => JsonSerializer.Serialize(text, Relaxed);

    /// <summary>
    /// <paramref name="text"/> with what lies between the line holding <paramref name="begin"/> and the line holding
    /// <paramref name="end"/> replaced by <paramref name="content"/> (both marker lines kept).
    /// </summary>
    /// <exception cref="InvalidOperationException">A marker is missing; the message says which and where it belongs.</exception>
    public static string Splice(string text, string begin, string end, string content, string file)
    {
        int b = text.IndexOf(begin, StringComparison.Ordinal);
        if (b < 0) throw new InvalidOperationException($"{file}: the marker '{begin}' is missing; put it on the line before the generated part.");
        int start = text.IndexOf('\n', b) + 1;
        int e = text.IndexOf(end, start, StringComparison.Ordinal);
        if (e < 0) throw new InvalidOperationException($"{file}: the marker '{end}' is missing; put it on the line after the generated part.");
        int stop = text.LastIndexOf('\n', e) + 1;
        return text[..start] + content + text[stop..];
    }
}
