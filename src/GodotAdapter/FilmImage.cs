using System;
using XPrimeRay.RendererCore.Film;
using XPrimeRay.SceneHost.Output;

namespace XPrimeRay.GodotAdapter;

/// <summary>
/// Film → 8-bit sRGB bytes for a Godot <c>Image</c> in FORMAT_RGB8 (3 bytes per pixel, row 0 at the top, as
/// the film stores it). Same tone mapping as the headless PNG writer, so the editor shows what the CLI writes.
/// </summary>
public static class FilmImage
{
    public static int ByteCount(FilmBuffer film) => film.Width * film.Height * 3;

    /// <summary>Writes into <paramref name="rgb8"/> (reused across frames); returns the number of NaN pixels.</summary>
    public static int ToRgb8(FilmBuffer film, double exposure, Span<byte> rgb8)
    {
        if (rgb8.Length < ByteCount(film)) throw new ArgumentException($"needs {ByteCount(film)} bytes, got {rgb8.Length}", nameof(rgb8));
        return ToneMapper.Map(film.Radiance, rgb8[..ByteCount(film)], new ToneMapSettings(exposure));
    }
}
