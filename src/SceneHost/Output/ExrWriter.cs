using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Linq;
using System.Text;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// OpenEXR 2 single-part scanline writer: any number of UINT, HALF or FLOAT channels, ZIP compression (blocks of
/// 16 scanlines, the format's byte reordering and delta predictor, zlib), string attributes for provenance. Channels are
/// stored in the byte order of their names, as the format requires. Output depends only on the input and the runtime's
/// zlib, like <see cref="PngEncoder"/>.
/// </summary>
public static class ExrWriter
{
    private const int LinesPerBlock = 16;   // ZIP_COMPRESSION's block height
    private const byte ZipCompression = 3;

    /// <summary>Attribute names longer than this would need the long-names flag, which older readers reject.</summary>
    public const int MaxNameLength = 31;

    /// <summary>Writes the image: <paramref name="channels"/> over <paramref name="width"/> × <paramref name="height"/> pixels,
    /// and each <paramref name="attributes"/> entry as a <c>string</c> attribute.</summary>
    /// <exception cref="ArgumentException">No channel, a duplicate or over-long name, or a channel that is too short.</exception>
    public static void Write(Stream stream, int width, int height, IReadOnlyList<ImageChannel> channels,
        IReadOnlyList<KeyValuePair<string, string>>? attributes = null)
    {
        ArgumentNullException.ThrowIfNull(stream);
        if (width <= 0 || height <= 0) throw new ArgumentException($"EXR dimensions must be positive, got {width}x{height}.");
        ImageChannel[] sorted = Sorted(channels, width * height);
        var header = new MemoryStream();
        header.Write([0x76, 0x2f, 0x31, 0x01, 2, 0, 0, 0]); // magic 20000630, version 2, single-part scanline, short names
        WriteAttribute(header, "channels", "chlist", ChannelList(sorted));
        WriteAttribute(header, "compression", "compression", [ZipCompression]);
        byte[] window = Box(0, 0, width - 1, height - 1);
        WriteAttribute(header, "dataWindow", "box2i", window);
        WriteAttribute(header, "displayWindow", "box2i", window);
        WriteAttribute(header, "lineOrder", "lineOrder", [0]); // increasing y
        WriteAttribute(header, "pixelAspectRatio", "float", Single(1f));
        WriteAttribute(header, "screenWindowCenter", "v2f", [.. Single(0f), .. Single(0f)]);
        WriteAttribute(header, "screenWindowWidth", "float", Single(1f));
        foreach (var (key, value) in attributes ?? [])
        {
            RequireName(key, "attribute");
            WriteAttribute(header, key, "string", Encoding.UTF8.GetBytes(value));
        }
        header.WriteByte(0);

        // The offset table precedes the blocks, so the blocks are compressed first (together no larger than the raw image).
        int blocks = (height + LinesPerBlock - 1) / LinesPerBlock;
        byte[][] chunks = new byte[blocks][];
        byte[] table = new byte[8 * blocks];
        long offset = header.Length + table.Length;
        for (int b = 0; b < blocks; b++)
        {
            chunks[b] = Block(sorted, width, height, b);
            BinaryPrimitives.WriteInt64LittleEndian(table.AsSpan(8 * b), offset);
            offset += chunks[b].Length;
        }
        stream.Write(header.GetBuffer(), 0, (int)header.Length);
        stream.Write(table);
        foreach (byte[] chunk in chunks) stream.Write(chunk);
    }

    private static ImageChannel[] Sorted(IReadOnlyList<ImageChannel> channels, int pixels)
    {
        if (channels.Count == 0) throw new ArgumentException("an EXR image needs at least one channel.");
        foreach (ImageChannel c in channels)
        {
            RequireName(c.Name, "channel");
            if ((long)(pixels - 1) * c.Stride + c.Offset >= c.Data.Length)
                throw new ArgumentException($"channel '{c.Name}' has {c.Data.Length} samples, too few for {pixels} pixels at stride {c.Stride}.");
        }
        var sorted = channels.OrderBy(c => c.Name, StringComparer.Ordinal).ToArray();
        for (int i = 1; i < sorted.Length; i++)
            if (sorted[i].Name == sorted[i - 1].Name) throw new ArgumentException($"two channels are named '{sorted[i].Name}'.");
        return sorted;
    }

    private static void RequireName(string name, string what)
    {
        if (name.Length is 0 or > MaxNameLength || name.Any(c => c is < ' ' or > '~'))
            throw new ArgumentException($"EXR {what} name '{name}' must be 1 to {MaxNameLength} printable ASCII characters.");
    }

    private static int Bytes(SampleType t) => t == SampleType.Half ? 2 : 4;

    /// <summary>One ZIP block: its first line, its size, and the compressed (or, if that is no smaller, raw) pixel bytes.</summary>
    private static byte[] Block(ImageChannel[] channels, int width, int height, int block)
    {
        int y0 = block * LinesPerBlock, lines = Math.Min(LinesPerBlock, height - y0);
        int lineBytes = channels.Sum(c => Bytes(c.Type)) * width;
        byte[] raw = new byte[lineBytes * lines];
        int o = 0;
        for (int y = y0; y < y0 + lines; y++)
            foreach (ImageChannel c in channels)
                for (int x = 0, p = y * width; x < width; x++, p++, o += Bytes(c.Type))
                    WriteSample(raw.AsSpan(o), c, p);
        byte[] packed = Compress(raw);
        byte[] data = packed.Length < raw.Length ? packed : raw;
        byte[] chunk = new byte[8 + data.Length];
        BinaryPrimitives.WriteInt32LittleEndian(chunk, y0);
        BinaryPrimitives.WriteInt32LittleEndian(chunk.AsSpan(4), data.Length);
        data.CopyTo(chunk, 8);
        return chunk;
    }

    private static void WriteSample(Span<byte> to, ImageChannel c, int pixel)
    {
        double v = c.Value(pixel);
        switch (c.Type)
        {
            case SampleType.Half: BinaryPrimitives.WriteHalfLittleEndian(to, (Half)(float)v); break;
            case SampleType.Float: BinaryPrimitives.WriteSingleLittleEndian(to, (float)v); break;
            default:
                if (!(v >= 0 && v <= uint.MaxValue) || v != Math.Floor(v))
                    throw new ArgumentException($"channel '{c.Name}' is UINT but holds {v} at pixel {pixel}.");
                BinaryPrimitives.WriteUInt32LittleEndian(to, (uint)v);
                break;
        }
    }

    /// <summary>ZIP_COMPRESSION's transform: bytes split into even and odd positions, then differences mod 256, then zlib.</summary>
    private static byte[] Compress(byte[] raw)
    {
        byte[] t = new byte[raw.Length];
        int half = (raw.Length + 1) / 2;
        for (int i = 0, a = 0, b = half; i < raw.Length; i++)
            if ((i & 1) == 0) t[a++] = raw[i]; else t[b++] = raw[i];
        for (int i = t.Length - 1; i > 0; i--) t[i] = (byte)(t[i] - t[i - 1] + 128);
        using var compressed = new MemoryStream();
        using (var zlib = new ZLibStream(compressed, CompressionLevel.Optimal, leaveOpen: true)) zlib.Write(t);
        return compressed.ToArray();
    }

    private static byte[] ChannelList(ImageChannel[] channels)
    {
        var list = new MemoryStream();
        foreach (ImageChannel c in channels)
        {
            list.Write(Encoding.ASCII.GetBytes(c.Name));
            list.WriteByte(0);
            list.Write(Int32((int)c.Type)); // UINT 0, HALF 1, FLOAT 2: SampleType's order
            list.Write([0, 0, 0, 0]);          // pLinear, reserved
            list.Write(Int32(1));
            list.Write(Int32(1));
        }
        list.WriteByte(0);
        return list.ToArray();
    }

    private static void WriteAttribute(Stream s, string name, string type, byte[] value)
    {
        s.Write(Encoding.ASCII.GetBytes(name)); s.WriteByte(0);
        s.Write(Encoding.ASCII.GetBytes(type)); s.WriteByte(0);
        s.Write(Int32(value.Length));
        s.Write(value);
    }

    private static byte[] Box(int x0, int y0, int x1, int y1) => [.. Int32(x0), .. Int32(y0), .. Int32(x1), .. Int32(y1)];

    private static byte[] Int32(int v) { byte[] b = new byte[4]; BinaryPrimitives.WriteInt32LittleEndian(b, v); return b; }

    private static byte[] Single(float v) { byte[] b = new byte[4]; BinaryPrimitives.WriteSingleLittleEndian(b, v); return b; }
}
