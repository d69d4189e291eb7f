using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Text;

namespace XPrimeRay.SceneHost.Tests.TestSupport;

/// <summary>
/// Test-side reader of single-part scanline OpenEXR files with NO or ZIP compression, written from the OpenEXR file
/// layout document (header attributes, offset table, chunks of 16 lines, the ZIP predictor and byte split undone),
/// sharing no code with the writer. Every sample comes back as its 4-byte pattern widened to float (HALF) or as is
/// (FLOAT, UINT reinterpreted), keyed by channel name, row 0 first.
/// </summary>
internal static class ExrTestReader
{
    public sealed record Image(int Width, int Height, Dictionary<string, int> Types, Dictionary<string, uint[]> Bits);

    public static Image Read(byte[] f)
    {
        if (BinaryPrimitives.ReadInt32LittleEndian(f) != 20000630) throw new InvalidDataException("bad EXR magic");
        if (f[4] != 2 || (f[5] & 0x16) != 0) throw new InvalidDataException("not a single-part scanline EXR 2 file");
        int at = 8;
        var channels = new List<(string Name, int Type)>();
        int compression = -1, x0 = 0, y0 = 0, x1 = -1, y1 = -1;
        while (f[at] != 0)
        {
            string name = Z(f, ref at), type = Z(f, ref at);
            int size = BinaryPrimitives.ReadInt32LittleEndian(f.AsSpan(at)); at += 4;
            var v = f.AsSpan(at, size);
            if (name == "channels")
                for (int p = at; f[p] != 0;)
                {
                    string c = Z(f, ref p);
                    channels.Add((c, BinaryPrimitives.ReadInt32LittleEndian(f.AsSpan(p))));
                    p += 16; // type, pLinear + 3 reserved, xSampling, ySampling
                }
            else if (name == "compression") compression = v[0];
            else if (name == "dataWindow")
            {
                x0 = BinaryPrimitives.ReadInt32LittleEndian(v); y0 = BinaryPrimitives.ReadInt32LittleEndian(v[4..]);
                x1 = BinaryPrimitives.ReadInt32LittleEndian(v[8..]); y1 = BinaryPrimitives.ReadInt32LittleEndian(v[12..]);
            }
            at += size;
        }
        at++;
        if (compression is not (0 or 3)) throw new InvalidDataException($"compression {compression} is not NO or ZIP");
        int w = x1 - x0 + 1, h = y1 - y0 + 1, lines = compression == 3 ? 16 : 1, chunks = (h + lines - 1) / lines;
        var bits = new Dictionary<string, uint[]>();
        var types = new Dictionary<string, int>();
        foreach (var (n, t) in channels) { bits[n] = new uint[w * h]; types[n] = t; }
        for (int c = 0; c < chunks; c++)
        {
            long offset = BinaryPrimitives.ReadInt64LittleEndian(f.AsSpan(at + 8 * c));
            int y = BinaryPrimitives.ReadInt32LittleEndian(f.AsSpan((int)offset)) - y0;
            int size = BinaryPrimitives.ReadInt32LittleEndian(f.AsSpan((int)offset + 4));
            int n = Math.Min(lines, h - y), raw = 0;
            foreach (var (_, t) in channels) raw += (t == 1 ? 2 : 4) * w * n;
            byte[] data = f.AsSpan((int)offset + 8, size).ToArray();
            if (size < raw) data = Unzip(data, raw);
            int p = 0;
            for (int line = y; line < y + n; line++)
                foreach (var (name, t) in channels)
                    for (int x = 0; x < w; x++)
                    {
                        bits[name][line * w + x] = t == 1
                            ? BitConverter.SingleToUInt32Bits((float)BitConverter.UInt16BitsToHalf(BinaryPrimitives.ReadUInt16LittleEndian(data.AsSpan(p))))
                            : BinaryPrimitives.ReadUInt32LittleEndian(data.AsSpan(p));
                        p += t == 1 ? 2 : 4;
                    }
        }
        return new Image(w, h, types, bits);
    }

    private static byte[] Unzip(byte[] packed, int raw)
    {
        using var z = new ZLibStream(new MemoryStream(packed), CompressionMode.Decompress);
        byte[] t = new byte[raw];
        z.ReadExactly(t);
        for (int i = 1; i < t.Length; i++) t[i] = (byte)(t[i - 1] + t[i] - 128);   // predictor: running sum
        byte[] o = new byte[raw];
        int half = (raw + 1) / 2;
        for (int i = 0; i < raw; i++) o[i] = (i & 1) == 0 ? t[i / 2] : t[half + i / 2];  // even bytes first, then odd
        return o;
    }

    private static string Z(byte[] f, ref int at)
    {
        int end = Array.IndexOf(f, (byte)0, at);
        string s = Encoding.ASCII.GetString(f, at, end - at);
        at = end + 1;
        return s;
    }
}
