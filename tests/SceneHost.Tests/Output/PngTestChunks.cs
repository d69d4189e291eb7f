using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;
using System.IO.Compression;
using System.Text;

namespace XPrimeRay.SceneHost.Tests.Output;

/// <summary>Test-side PNG chunk reader with its own bit-at-a-time CRC, independent of the encoder's table code.</summary>
internal static class PngTestChunks
{
    public sealed record Chunk(string Type, byte[] Data, uint StoredCrc);

    public static List<Chunk> Parse(byte[] png)
    {
        byte[] signature = { 137, 80, 78, 71, 13, 10, 26, 10 };
        if (!png.AsSpan(0, 8).SequenceEqual(signature))
            throw new InvalidDataException("bad PNG signature");
        var chunks = new List<Chunk>();
        int pos = 8;
        while (pos < png.Length)
        {
            int length = BinaryPrimitives.ReadInt32BigEndian(png.AsSpan(pos));
            string type = Encoding.ASCII.GetString(png, pos + 4, 4);
            byte[] data = png.AsSpan(pos + 8, length).ToArray();
            uint crc = BinaryPrimitives.ReadUInt32BigEndian(png.AsSpan(pos + 8 + length));
            chunks.Add(new Chunk(type, data, crc));
            pos += 12 + length;
        }
        return chunks;
    }

    /// <summary>CRC-32 computed one bit at a time straight from the polynomial definition (no table).</summary>
    public static uint BitwiseCrc(ReadOnlySpan<byte> bytes)
    {
        uint register = 0xFFFFFFFF;
        foreach (byte b in bytes)
        {
            register ^= b;
            for (int bit = 0; bit < 8; bit++)
                register = (register >> 1) ^ ((register & 1) * 0xEDB88320u);
        }
        return ~register;
    }

    public static uint ChunkCrc(Chunk chunk)
    {
        byte[] buffer = new byte[4 + chunk.Data.Length];
        Encoding.ASCII.GetBytes(chunk.Type, buffer);
        chunk.Data.CopyTo(buffer, 4);
        return BitwiseCrc(buffer);
    }

    /// <summary>Filter-type byte of each row, from the inflated IDAT stream.</summary>
    public static byte[] RowFilterTypes(byte[] png, int rowBytes, int height)
    {
        using var idat = new MemoryStream();
        foreach (var chunk in Parse(png))
            if (chunk.Type == "IDAT")
                idat.Write(chunk.Data);
        idat.Position = 0;
        using var inflater = new ZLibStream(idat, CompressionMode.Decompress);
        using var raw = new MemoryStream();
        inflater.CopyTo(raw);
        byte[] bytes = raw.ToArray();
        if (bytes.Length != (rowBytes + 1) * height)
            throw new InvalidDataException($"inflated {bytes.Length} bytes, expected {(rowBytes + 1) * height}");
        byte[] types = new byte[height];
        for (int y = 0; y < height; y++)
            types[y] = bytes[y * (rowBytes + 1)];
        return types;
    }
}
