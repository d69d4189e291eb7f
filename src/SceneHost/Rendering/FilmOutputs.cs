using System;
using System.Collections.Generic;
using System.Linq;
using XPrimeRay.RendererCore.Config;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.SceneHost.Rendering;

/// <summary>
/// The image files of one film, added to an <see cref="OutputSet"/>: the PNG, the linear image and the AOV arrays a
/// request names. A render and a merge of a split render's parts both write through here, so the same film and request
/// give the same bytes whichever made the film.
/// </summary>
public static class FilmOutputs
{
    /// <summary>
    /// Adds every image output of <paramref name="request"/> for <paramref name="film"/> (of which <paramref name="rowsDone"/>
    /// rows hold samples, as the provenance records) to <paramref name="set"/>; returns the tone-mapped 8-bit RGB (the overlay
    /// paints on it) and in <paramref name="nanPixels"/> the pixels with a NaN channel (written black in the PNG).
    /// </summary>
    public static byte[] Add(OutputSet set, EffectiveConfig config, RenderRequest request, FilmBuffer film, int rowsDone, out int nanPixels)
    {
        var entries = Provenance.Entries(config, request, rowsDone);
        var tone = new ToneMapSettings(config.Scene.Render.Exposure, request.ToneCurve);
        byte[] rgb = ToneMapper.Map(film.Radiance, tone, out nanPixels);
        byte[] png = PngEncoder.Encode(rgb, film.Width, film.Height, 3, Provenance.ForPng(entries, request.ToneCurve));
        if (request.OutputPng == RenderRequest.StandardOutput)
            set.AddStream("standard output", png, request.OpenStandardOutput ?? Console.OpenStandardOutput);
        else set.Add(request.OutputPng, png);
        if (request.OutputLinear is { } linear)
            set.Add(linear, LayeredImage.IsSupported(linear)
                ? LayeredImage.Encoder(linear, film, EmbeddedAovs(request), entries, config.Values, request.ExrSampleType)
                : LinearImageWriter.Encoder(linear, film.Radiance, film.Width, film.Height, entries));
        foreach (var (name, path) in request.Aovs.OrderBy(a => a.Key, StringComparer.Ordinal)) set.Add(path, AovWriter.Encoder(name, film));
        return rgb;
    }

    /// <summary>The AOVs an EXR or FITS output holds: every one the request names, with or without a .npy file, in name order.</summary>
    public static IReadOnlyList<string> EmbeddedAovs(RenderRequest r) =>
        r.Aovs.Keys.Concat(r.EmbeddedAovs).Distinct(StringComparer.Ordinal).OrderBy(a => a, StringComparer.Ordinal).ToList();
}
