using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Text;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// Minimal PNG writer: 8-bit truecolour (RGB) or truecolour with alpha (RGBA), non-interlaced,
/// per-row adaptive filtering, text metadata. Output bytes depend only on the input and the
/// runtime's zlib, so the same build always produces the same file for the same pixels.
/// </summary>
public static class PngEncoder
{
    private static readonly byte[] Signature = { 137, 80, 78, 71, 13, 10, 26, 10 };
    private const int MaxIdatChunk = 1 << 18;

    /// <summary>
    /// Encodes top-to-bottom, left-to-right interleaved 8-bit pixels with <paramref name="channels"/> = 3 (RGB) or 4 (RGBA).
    /// Each text entry becomes a tEXt chunk, or an iTXt chunk (UTF-8) when the value is not Latin-1.
    /// </summary>
    /// <exception cref="ArgumentException">Bad dimensions, channel count, pixel length, or a keyword that PNG forbids
    /// (must be 1–79 printable Latin-1 characters without leading, trailing or double spaces).</exception>
    public static byte[] Encode(ReadOnlySpan<byte> rgb, int width, int height, int channels,
        IReadOnlyList<KeyValuePair<string, string>>? text = null)
    {
        if (channels != 3 && channels != 4)
            throw new ArgumentException($"PNG channels must be 3 (RGB) or 4 (RGBA), got {channels}.", nameof(channels));
        if (width <= 0 || height <= 0)
            throw new ArgumentException($"PNG dimensions must be positive, got {width}x{height}.");
        long rowBytes = (long)width * channels;
        if ((rowBytes + 1) * height > Array.MaxLength)
            throw new ArgumentException($"PNG {width}x{height} is too large to encode in memory.");
        if (rgb.Length != rowBytes * height)
            throw new ArgumentException($"Pixel buffer has {rgb.Length} bytes; {width}x{height}x{channels} needs {rowBytes * height}.", nameof(rgb));

        using var png = new MemoryStream();
        png.Write(Signature);
        WriteChunk(png, "IHDR", BuildHeader(width, height, channels));
        if (text != null)
            foreach (var entry in text)
                WriteTextChunk(png, entry.Key, entry.Value);
        WriteImageData(png, Compress(rgb, (int)rowBytes, height, channels));
        WriteChunk(png, "IEND", ReadOnlySpan<byte>.Empty);
        return png.ToArray();
    }

    /// <summary>Encodes as <see cref="Encode"/> and writes the file atomically via <see cref="AtomicFileWriter"/>.</summary>
    public static void WriteFile(string path, ReadOnlySpan<byte> rgb, int width, int height, int channels,
        IReadOnlyList<KeyValuePair<string, string>>? text = null) =>
        AtomicFileWriter.WriteAllBytes(path, Encode(rgb, width, height, channels, text));

    private static byte[] BuildHeader(int width, int height, int channels)
    {
        byte[] header = new byte[13];
        BinaryPrimitives.WriteInt32BigEndian(header.AsSpan(0), width);
        BinaryPrimitives.WriteInt32BigEndian(header.AsSpan(4), height);
        header[8] = 8;                               // bit depth
        header[9] = (byte)(channels == 4 ? 6 : 2);   // colour type: truecolour(+alpha)
        header[10] = 0;                              // compression: deflate
        header[11] = 0;                              // filter method: adaptive
        header[12] = 0;                              // no interlace
        return header;
    }

    private static byte[] Compress(ReadOnlySpan<byte> pixels, int rowBytes, int height, int channels)
    {
        using var compressed = new MemoryStream();
        // zlib's default level, not its smallest: on the bundled scenes' renders level 9 cost 2.4–4× the CPU time
        // (kerr-disk 1024²: 181 vs 61 ms) for files 3–10 % smaller.
        using (var zlib = new ZLibStream(compressed, CompressionLevel.Optimal, leaveOpen: true))
        {
            byte[] filtered = new byte[rowBytes + 1];
            byte[] previous = new byte[rowBytes]; // the row above the first row is defined as zeros
            for (int y = 0; y < height; y++)
            {
                ReadOnlySpan<byte> row = pixels.Slice(y * rowBytes, rowBytes);
                PngRowFilter.FilterBest(row, previous, channels, filtered);
                zlib.Write(filtered);
                row.CopyTo(previous);
            }
        }
        return compressed.ToArray();
    }

    private static void WriteImageData(Stream png, byte[] zlibData)
    {
        for (int offset = 0; offset < zlibData.Length; offset += MaxIdatChunk)
            WriteChunk(png, "IDAT", zlibData.AsSpan(offset, Math.Min(MaxIdatChunk, zlibData.Length - offset)));
    }

    private static void WriteTextChunk(Stream png, string key, string value)
    {
        ValidateKeyword(key);
        ArgumentNullException.ThrowIfNull(value);
        if (value.Contains('\0'))
            throw new ArgumentException($"PNG text value for '{key}' contains a NUL character.");

        var body = new MemoryStream();
        body.Write(Encoding.Latin1.GetBytes(key));
        body.WriteByte(0);
        if (IsLatin1(value))
        {
            body.Write(Encoding.Latin1.GetBytes(value));
            WriteChunk(png, "tEXt", body.ToArray());
        }
        else
        {
            // iTXt: uncompressed, empty language tag and empty translated keyword, UTF-8 text.
            body.Write(stackalloc byte[] { 0, 0, 0, 0 });
            body.Write(Encoding.UTF8.GetBytes(value));
            WriteChunk(png, "iTXt", body.ToArray());
        }
    }

    private static void ValidateKeyword(string key)
    {
        ArgumentNullException.ThrowIfNull(key);
        bool ok = key.Length is >= 1 and <= 79 && key[0] != ' ' && key[^1] != ' ' && !key.Contains("  ");
        foreach (char c in key)
            ok &= c is (>= ' ' and <= '~') or (>= '\u00A1' and <= '\u00FF');
        if (!ok)
            throw new ArgumentException($"PNG text keyword '{key}' must be 1-79 printable Latin-1 characters without leading, trailing or double spaces.");
    }

    private static bool IsLatin1(string s)
    {
        foreach (char c in s)
            if (c > '\u00FF')
                return false;
        return true;
    }

    private static void WriteChunk(Stream png, string type, ReadOnlySpan<byte> data)
    {
        Span<byte> word = stackalloc byte[4];
        BinaryPrimitives.WriteInt32BigEndian(word, data.Length);
        png.Write(word);
        Span<byte> typeBytes = stackalloc byte[4];
        Encoding.ASCII.GetBytes(type, typeBytes);
        png.Write(typeBytes);
        png.Write(data);
        uint crc = Crc32.Finish(Crc32.Update(Crc32.Update(Crc32.Start, typeBytes), data));
        BinaryPrimitives.WriteUInt32BigEndian(word, crc);
        png.Write(word);
    }
}
