using System;
using System.IO;

namespace XPrimeRay.SceneHost.Output;

/// <summary>Writes linear float RGB in the format named by the file extension: .pfm or .hdr (case-insensitive).</summary>
public static class LinearImageWriter
{
    /// <summary>True when <paramref name="path"/> has an extension this writer understands.</summary>
    public static bool IsSupported(string path) => FormatOf(path) != null;

    /// <summary>Atomically writes top-to-bottom interleaved linear RGB to <paramref name="path"/>.</summary>
    /// <exception cref="OutputException">Unsupported extension, or the file system refused the write.</exception>
    public static void Write(string path, float[] rgb, int width, int height) => AtomicFileWriter.Write(path, Encoder(path, rgb, width, height));

    /// <summary>What <see cref="Write"/> puts in the file, for writing it as part of an <see cref="OutputSet"/>.</summary>
    /// <exception cref="OutputException">Unsupported extension.</exception>
    /// <remarks><paramref name="header"/>: provenance for the formats that carry it (.hdr header lines; .pfm has no room for any).</remarks>
    public static Action<Stream> Encoder(string path, float[] rgb, int width, int height,
        System.Collections.Generic.IReadOnlyList<System.Collections.Generic.KeyValuePair<string, string>>? header = null)
    {
        LinearImageChecks.RequireRgb(rgb.Length, width, height);
        return FormatOf(path) switch
        {
            ".pfm" => stream => PfmWriter.Write(stream, rgb, width, height),
            ".hdr" => stream => RadianceHdrWriter.Write(stream, rgb, width, height, header),
            _ => throw new OutputException($"Cannot write linear image '{path}': unsupported extension '{Path.GetExtension(path)}' (use .pfm or .hdr)."),
        };
    }

    private static string? FormatOf(string path)
    {
        string extension = Path.GetExtension(path ?? string.Empty).ToLowerInvariant();
        return extension is ".pfm" or ".hdr" ? extension : null;
    }
}
