using System;
using System.Collections.Generic;
using System.IO;
using System.Linq;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// The float image formats that hold the AOVs beside the radiance and the provenance in their headers: OpenEXR (.exr:
/// R, G, B in half or float, each AOV as extra channels, every provenance entry as a string attribute) and FITS (.fits,
/// .fit: the radiance as a three-plane float image, each AOV as an IMAGE extension named after it, the provenance and
/// every effective configuration value as HIERARCH header cards, their keywords upper-cased).
/// </summary>
public static class LayeredImage
{
    /// <summary>True for a path this writer understands (.exr, .fits, .fit; any case).</summary>
    public static bool IsSupported(string path) => Kind(path) is not null;

    /// <summary>FITS HIERARCH prefix of the effective configuration's values (upper-cased in the file): <c>HIERARCH XPRIMERAY.CONFIG.FILM.SPP = '16'</c>.</summary>
    public const string FitsConfigPrefix = "xprimeray.config.";

    /// <summary>What the file at <paramref name="path"/> holds, for an <see cref="OutputSet"/>.</summary>
    /// <param name="path">The output; its extension picks the format.</param>
    /// <param name="film">The rendered film.</param>
    /// <param name="aovs">AOV names (<see cref="AovWriter.Names"/>) stored beside the radiance, in this order.</param>
    /// <param name="entries">Provenance (<see cref="Provenance.Entries"/>).</param>
    /// <param name="config">The effective configuration's values, one FITS card each (EXR holds them in the config entry).</param>
    /// <param name="exrType">Half or Float for the EXR radiance channels (FITS radiance is always 32-bit float).</param>
    public static Action<Stream> Encoder(string path, FilmBuffer film, IReadOnlyList<string> aovs,
        IReadOnlyList<KeyValuePair<string, string>> entries, IReadOnlyDictionary<string, string> config, SampleType exrType)
    {
        if (Kind(path) == ".exr")
        {
            var channels = FilmLayers.Radiance(film, exrType).Concat(aovs.SelectMany(a => FilmLayers.Aov(a, film))).ToList();
            return s => ExrWriter.Write(s, film.Width, film.Height, channels, entries);
        }
        if (Kind(path) is null) throw new OutputException($"Cannot write '{path}': unsupported extension '{Path.GetExtension(path)}' (use .exr, .fits or .fit).");
        var cards = new FitsCards();
        cards.Comment("Linear radiance in planes R, G, B (plane 1, 2, 3); row 1 is the image's bottom row.");
        // The configuration text keeps its line breaks as \u000A (FitsCards' escape), so its SHA-256 can be checked
        // against the hash; one card per value (upper-cased keywords) serves lookups such as XPRIMERAY.CONFIG.FILM.SPP.
        foreach (var (key, value) in entries) cards.String(key, value);
        foreach (var (key, value) in config.OrderBy(c => c.Key, StringComparer.Ordinal)) cards.String(FitsConfigPrefix + key, value);
        var primary = new FitsImage("", FilmLayers.Radiance(film, SampleType.Float), cards);
        var extensions = aovs.Select(a => new FitsImage(a, FilmLayers.Aov(a, film))).ToList();
        return s => FitsWriter.Write(s, film.Width, film.Height, primary, extensions);
    }

    private static string? Kind(string path)
    {
        string e = Path.GetExtension(path ?? "").ToLowerInvariant();
        return e is ".exr" ? ".exr" : e is ".fits" or ".fit" ? ".fits" : null;
    }
}
