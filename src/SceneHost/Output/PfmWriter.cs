using System;
using System.Buffers.Binary;
using System.IO;
using System.Text;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// Portable Float Map (colour, "PF") writer: ASCII header, little-endian float32 samples
/// (scale −1.0 declares little-endian), rows stored bottom to top as the format requires.
/// Samples are written bit for bit, NaN and infinities included.
/// </summary>
public static class PfmWriter
{
    /// <summary>The exact header for a colour PFM of the given size.</summary>
    public static string Header(int width, int height) => $"PF\n{width} {height}\n-1.0\n";

    /// <summary>Writes top-to-bottom interleaved linear RGB as a PFM stream.</summary>
    public static void Write(Stream stream, ReadOnlySpan<float> rgb, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(stream);
        LinearImageChecks.RequireRgb(rgb.Length, width, height);
        stream.Write(Encoding.ASCII.GetBytes(Header(width, height)));
        int rowFloats = width * 3;
        byte[] row = new byte[rowFloats * sizeof(float)];
        for (int y = height - 1; y >= 0; y--)
        {
            ReadOnlySpan<float> source = rgb.Slice(y * rowFloats, rowFloats);
            for (int i = 0; i < rowFloats; i++)
                BinaryPrimitives.WriteSingleLittleEndian(row.AsSpan(i * sizeof(float)), source[i]);
            stream.Write(row);
        }
    }

    /// <summary>Writes a PFM file atomically.</summary>
    public static void WriteFile(string path, float[] rgb, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(rgb);
        LinearImageChecks.RequireRgb(rgb.Length, width, height);
        AtomicFileWriter.Write(path, stream => Write(stream, rgb, width, height));
    }
}
