using System;
using System.Globalization;
using System.Text;

namespace XPrimeRay.SceneHost.Images;

/// <summary>
/// Radiance RGBE (.hdr) decoder: flat, old-style run-length and adaptive ("new") run-length scanlines,
/// orientations "-Y h +X w" (top row first) and "+Y h +X w" (bottom row first).
/// </summary>
/// <remarks>
/// Own decoder rather than StbImageSharp's, whose 2.30.16 port decodes only the first row of flat
/// (non-RLE) files — every file narrower than 8 pixels among them. EXPOSURE header lines are ignored,
/// as most loaders do.
/// </remarks>
public static class RadianceHdrReader
{
    /// <summary>True when <paramref name="data"/> starts with a Radiance magic line.</summary>
    public static bool LooksLikeRadiance(ReadOnlySpan<byte> data) =>
        data.StartsWith("#?RADIANCE"u8) || data.StartsWith("#?RGBE"u8);

    /// <summary>Decodes to top-to-bottom linear RGB.</summary>
    /// <exception cref="FormatException">Malformed header, unsupported layout or pixel format, or truncated data.</exception>
    public static LinearRgbImage Decode(ReadOnlySpan<byte> data)
    {
        if (!LooksLikeRadiance(data))
            throw new FormatException("not a Radiance HDR file (missing '#?RADIANCE' magic)");
        int pos = 0;
        ReadLine(data, ref pos); // magic
        for (string line = ReadLine(data, ref pos); line.Length > 0; line = ReadLine(data, ref pos))
            if (line.StartsWith("FORMAT=", StringComparison.Ordinal) && line != "FORMAT=32-bit_rle_rgbe")
                throw new FormatException("unsupported Radiance pixel format (only FORMAT=32-bit_rle_rgbe)");

        (int width, int height, bool topFirst) = ParseResolution(ReadLine(data, ref pos));
        // Every scanline takes at least 4 bytes; checking that first keeps a lying header from allocating gigabytes.
        if ((long)width * height > Files.InputLimits.ImagePixels)
            throw new FormatException($"Radiance image {width}x{height} has more than the {Files.InputLimits.ImagePixels} pixels an image may have");
        if ((long)height * 4 > data.Length - pos || (long)width * height * 3 > Array.MaxLength)
            throw new FormatException($"Radiance image {width}x{height} does not fit the {data.Length - pos} bytes of pixel data");
        float[] pixels = new float[(long)width * height * 3];
        byte[] scanline = new byte[width * 4];
        for (int fileRow = 0; fileRow < height; fileRow++)
        {
            ReadScanline(data, ref pos, scanline, width);
            int y = topFirst ? fileRow : height - 1 - fileRow;
            for (int x = 0; x < width; x++)
                ToFloat(scanline.AsSpan(4 * x, 4), pixels.AsSpan((y * width + x) * 3, 3));
        }
        return new LinearRgbImage(pixels, width, height);
    }

    /// <summary>RGBE → float exactly: mantissa · 2^(e − 136), zero exponent meaning black.</summary>
    public static void ToFloat(ReadOnlySpan<byte> rgbe, Span<float> rgb)
    {
        if (rgbe[3] == 0)
        {
            rgb[0] = rgb[1] = rgb[2] = 0;
            return;
        }
        int shift = rgbe[3] - 136;
        for (int c = 0; c < 3; c++)
            rgb[c] = (float)Math.ScaleB(rgbe[c], shift);
    }

    private static (int Width, int Height, bool TopFirst) ParseResolution(string line)
    {
        string[] parts = line.Split(' ', StringSplitOptions.RemoveEmptyEntries);
        if (parts.Length != 4 || (parts[0] != "-Y" && parts[0] != "+Y") || parts[2] != "+X"
            || !int.TryParse(parts[1], NumberStyles.None, CultureInfo.InvariantCulture, out int height)
            || !int.TryParse(parts[3], NumberStyles.None, CultureInfo.InvariantCulture, out int width)
            || width <= 0 || height <= 0)
            throw new FormatException("unsupported Radiance resolution line (expected '-Y h +X w' or '+Y h +X w')");
        return (width, height, parts[0] == "-Y");
    }

    private static void ReadScanline(ReadOnlySpan<byte> data, ref int pos, byte[] scanline, int width)
    {
        Need(data, pos, 4);
        bool adaptiveRle = width is >= 8 and <= 32767 && data[pos] == 2 && data[pos + 1] == 2 && (data[pos + 2] & 0x80) == 0;
        if (adaptiveRle)
            ReadAdaptiveRle(data, ref pos, scanline, width);
        else
            ReadFlatOrOldRle(data, ref pos, scanline, width);
    }

    private static void ReadAdaptiveRle(ReadOnlySpan<byte> data, ref int pos, byte[] scanline, int width)
    {
        int encodedWidth = (data[pos + 2] << 8) | data[pos + 3];
        if (encodedWidth != width)
            throw new FormatException($"Radiance scanline length {encodedWidth} differs from image width {width}");
        pos += 4;
        for (int channel = 0; channel < 4; channel++)
        {
            int x = 0;
            while (x < width)
            {
                Need(data, pos, 1);
                int count = data[pos++];
                bool run = count > 128;
                if (run) count -= 128;
                if (count == 0 || count > width - x)
                    throw new FormatException("corrupt Radiance run-length data");
                Need(data, pos, run ? 1 : count);
                for (int k = 0; k < count; k++)
                    scanline[4 * (x + k) + channel] = run ? data[pos] : data[pos + k];
                pos += run ? 1 : count;
                x += count;
            }
        }
    }

    // Flat RGBE pixels, where a pixel (1, 1, 1, n) repeats the previous pixel n times, and consecutive
    // repeat pixels scale their count by 256 each (the original Radiance encoding).
    private static void ReadFlatOrOldRle(ReadOnlySpan<byte> data, ref int pos, byte[] scanline, int width)
    {
        int x = 0, shift = 0;
        while (x < width)
        {
            Need(data, pos, 4);
            ReadOnlySpan<byte> pixel = data.Slice(pos, 4);
            pos += 4;
            if (pixel[0] == 1 && pixel[1] == 1 && pixel[2] == 1)
            {
                if (x == 0)
                    throw new FormatException("corrupt Radiance data: repeat code at start of scanline");
                long repeat = (long)pixel[3] << shift;
                if (repeat > width - x)
                    throw new FormatException("corrupt Radiance run-length data");
                for (long k = 0; k < repeat; k++, x++)
                    scanline.AsSpan(4 * (x - 1), 4).CopyTo(scanline.AsSpan(4 * x, 4));
                shift += 8;
                continue;
            }
            pixel.CopyTo(scanline.AsSpan(4 * x, 4));
            x++;
            shift = 0;
        }
    }

    private static string ReadLine(ReadOnlySpan<byte> data, ref int pos)
    {
        int end = data.Slice(pos).IndexOf((byte)'\n');
        if (end < 0 || end > 4096)
            throw new FormatException("Radiance header truncated");
        string line = Encoding.ASCII.GetString(data.Slice(pos, end)).TrimEnd('\r');
        pos += end + 1;
        return line;
    }

    private static void Need(ReadOnlySpan<byte> data, int pos, int count)
    {
        if (data.Length - pos < count)
            throw new FormatException("Radiance pixel data truncated");
    }
}
