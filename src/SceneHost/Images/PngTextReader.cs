using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.Text;

namespace XPrimeRay.SceneHost.Images;

/// <summary>
/// The tEXt chunks of a PNG file as keyword → text (Latin-1, as the PNG specification defines them): the provenance a
/// render stamps into its image (<see cref="Rendering.Provenance"/>), read back to tell whether an image on disk is
/// already the one a render would write.
/// </summary>
public static class PngTextReader
{
    private static ReadOnlySpan<byte> Signature => [0x89, (byte)'P', (byte)'N', (byte)'G', 0x0D, 0x0A, 0x1A, 0x0A];

    /// <summary>The text entries of the PNG at <paramref name="path"/>; null when it is missing, unreadable or not a well-formed PNG.</summary>
    public static IReadOnlyDictionary<string, string>? TryRead(string path)
    {
        byte[] bytes;
        try { bytes = File.ReadAllBytes(path); }
        catch (Exception e) when (e is IOException or UnauthorizedAccessException) { return null; }
        return TryParse(bytes);
    }

    /// <summary>The text entries of a PNG held in memory; null when it is not a well-formed PNG up to its IEND chunk.</summary>
    public static IReadOnlyDictionary<string, string>? TryParse(ReadOnlySpan<byte> png)
    {
        if (!png.StartsWith(Signature)) return null;
        var entries = new Dictionary<string, string>(StringComparer.Ordinal);
        int at = Signature.Length;
        while (at + 12 <= png.Length)
        {
            uint length = BinaryPrimitives.ReadUInt32BigEndian(png[at..]);
            if (length > int.MaxValue || at + 12 + (long)length > png.Length) return null;
            ReadOnlySpan<byte> type = png.Slice(at + 4, 4), data = png.Slice(at + 8, (int)length);
            if (type.SequenceEqual("IEND"u8)) return entries;
            if (type.SequenceEqual("tEXt"u8))
            {
                int nul = data.IndexOf((byte)0);
                if (nul <= 0) return null;
                entries[Encoding.Latin1.GetString(data[..nul])] = Encoding.Latin1.GetString(data[(nul + 1)..]);
            }
            at += 12 + (int)length;
        }
        return null; // no IEND: a truncated file is not an image to keep
    }
}
