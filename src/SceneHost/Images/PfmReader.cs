using System;
using System.Buffers.Binary;
using System.Globalization;
using System.Text;

namespace XPrimeRay.SceneHost.Images;

/// <summary>Portable Float Map decoder: colour ("PF") or greyscale ("Pf", replicated to RGB), either byte order.</summary>
public static class PfmReader
{
    /// <summary>True when <paramref name="data"/> starts like a PFM file.</summary>
    public static bool LooksLikePfm(ReadOnlySpan<byte> data) =>
        data.Length >= 3 && data[0] == 'P' && (data[1] == 'F' || data[1] == 'f') && IsSpace(data[2]);

    /// <summary>Decodes to top-to-bottom linear RGB.</summary>
    /// <exception cref="FormatException">Malformed header or truncated data.</exception>
    public static LinearRgbImage Decode(ReadOnlySpan<byte> data)
    {
        if (!LooksLikePfm(data))
            throw new FormatException("not a PFM file (missing 'PF'/'Pf' magic)");
        int channels = data[1] == 'F' ? 3 : 1;
        int pos = 2;
        int width = ParseInt(NextToken(data, ref pos), "width");
        int height = ParseInt(NextToken(data, ref pos), "height");
        string scaleText = NextToken(data, ref pos);
        if (!double.TryParse(scaleText, NumberStyles.Float, CultureInfo.InvariantCulture, out double scale) || scale == 0 || !double.IsFinite(scale))
            throw new FormatException("bad PFM scale (the third header value must be a finite, non-zero number)");
        pos++; // exactly one whitespace byte separates the header from the samples

        long needed = (long)width * height * channels * sizeof(float);
        if (width <= 0 || height <= 0)
            throw new FormatException($"bad PFM size {width}x{height}");
        if ((long)width * height > Files.InputLimits.ImagePixels)
            throw new FormatException($"PFM image {width}x{height} has more than the {Files.InputLimits.ImagePixels} pixels an image may have");
        if (data.Length - pos < needed)
            throw new FormatException($"PFM data truncated: {data.Length - pos} bytes, {needed} needed");

        bool littleEndian = scale < 0;
        float[] pixels = new float[(long)width * height * 3];
        ReadOnlySpan<byte> samples = data.Slice(pos);
        for (int fileRow = 0; fileRow < height; fileRow++)
        {
            int y = height - 1 - fileRow; // PFM stores the bottom row first
            for (int x = 0; x < width; x++)
            {
                for (int c = 0; c < 3; c++)
                {
                    int source = ((fileRow * width + x) * channels + (channels == 3 ? c : 0)) * sizeof(float);
                    ReadOnlySpan<byte> bytes = samples.Slice(source, sizeof(float));
                    pixels[(y * width + x) * 3 + c] = littleEndian
                        ? BinaryPrimitives.ReadSingleLittleEndian(bytes)
                        : BinaryPrimitives.ReadSingleBigEndian(bytes);
                }
            }
        }
        return new LinearRgbImage(pixels, width, height);
    }

    private static string NextToken(ReadOnlySpan<byte> data, ref int pos)
    {
        while (pos < data.Length && IsSpace(data[pos])) pos++;
        int start = pos;
        while (pos < data.Length && !IsSpace(data[pos]) && pos - start < 64) pos++;
        if (pos == start || pos >= data.Length)
            throw new FormatException("PFM header truncated");
        return Encoding.ASCII.GetString(data.Slice(start, pos - start));
    }

    private static int ParseInt(string token, string what) =>
        int.TryParse(token, NumberStyles.None, CultureInfo.InvariantCulture, out int value)
            ? value
            : throw new FormatException($"bad PFM {what} (not a whole number)");

    private static bool IsSpace(byte b) => b is (byte)' ' or (byte)'\n' or (byte)'\r' or (byte)'\t';
}
