using System;
using System.Text;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.RendererCore.Transport;
using XPrimeRay.SceneHost.SceneFile;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// Writes docs/OUTPUTS.md's AOV and termination-code tables from their declarations (<see cref="FilmAovs"/>,
/// <see cref="TerminationCodes"/>), between two marker comments.
/// </summary>
internal static class OutputDocWriter
{
    public const string File = "docs/OUTPUTS.md";
    public const string Begin = "<!-- BEGIN GENERATED output tables", End = "<!-- END GENERATED output tables";

    /// <summary>The document with the text between the markers regenerated.</summary>
    /// <exception cref="InvalidOperationException">A marker is missing.</exception>
    public static string Refresh(string doc) => GeneratedText.Splice(doc, Begin, End, Tables(), File);

    public static string Tables()
    {
        var s = new StringBuilder();
        s.Append("| AOV | NumPy array | OpenEXR / FITS | Samples | Meaning |\n|---|---|---|---|---|\n");
        foreach (FilmAov a in FilmAovs.All)
        {
            string shape = a.ComponentNames.Length > 0 ? $"(H, W, {a.Components})" : "(H, W)";
            string layer = a.Kind switch { AovKind.Code or AovKind.Count => "UINT", _ => "FLOAT" };
            string channels = a.ComponentNames.Length > 0 ? string.Join(", ", Array.ConvertAll(a.ComponentNames.ToCharArray(), c => $"`{a.Name}.{c}`")) : $"`{a.Name}`";
            s.Append($"| `{a.Name}` | {a.NumpyType} {shape} | {layer}: {channels} | {(a.SummedOverSamples ? "all, summed" : "sample 0")} | {a.Meaning} |\n");
        }
        s.Append("\n| Code | Termination | Meaning |\n|---|---|---|\n");
        foreach (var e in TerminationCodes.All) s.Append($"| {(byte)e.Code} | {e.Label} | {e.Meaning} |\n");
        return s.ToString();
    }
}
