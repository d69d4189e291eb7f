using System;
using System.IO;
using System.Text;

namespace XPrimeRay.SceneHost.Output;

/// <summary>
/// Radiance RGBE (.hdr) writer: shared 8-bit exponent per pixel, top-to-bottom scanlines ("-Y h +X w"),
/// adaptive run-length encoded where the format allows it (8 ≤ width &lt; 32768), flat otherwise.
/// Each channel is truncated to a multiple of 2^(e−8), where 2^e bounds the pixel's largest channel, so the
/// absolute error per channel is below max(r,g,b)/128.
/// </summary>
public static class RadianceHdrWriter
{
    private const int MinRleWidth = 8, MaxRleWidth = 32767;

    /// <summary>Writes top-to-bottom interleaved linear RGB as a Radiance HDR stream.</summary>
    /// <remarks>NaN and negative channels are stored as 0; +∞ and values beyond the RGBE range as the largest representable value.
    /// Each <paramref name="header"/> entry becomes a <c>KEY=value</c> header line (Radiance readers skip variables they
    /// do not know); entries whose value spans lines are left out, since a header line cannot hold a line break.</remarks>
    public static void Write(Stream stream, ReadOnlySpan<float> rgb, int width, int height,
        System.Collections.Generic.IReadOnlyList<System.Collections.Generic.KeyValuePair<string, string>>? header = null)
    {
        ArgumentNullException.ThrowIfNull(stream);
        LinearImageChecks.RequireRgb(rgb.Length, width, height);
        var head = new StringBuilder("#?RADIANCE\n");
        foreach (var (key, value) in header ?? [])
            if (!value.Contains('\n') && !value.Contains('\r') && !key.Contains('=')) head.Append(key).Append('=').Append(value).Append('\n');
        head.Append($"FORMAT=32-bit_rle_rgbe\n\n-Y {height} +X {width}\n");
        stream.Write(Encoding.UTF8.GetBytes(head.ToString()));

        bool rle = width is >= MinRleWidth and <= MaxRleWidth;
        byte[] pixels = new byte[width * 4];
        byte[] planar = new byte[width];
        byte[] encoded = new byte[width * 2 + 4];
        byte[] scanlineStart = { 2, 2, (byte)(width >> 8), (byte)(width & 0xFF) };
        for (int y = 0; y < height; y++)
        {
            ReadOnlySpan<float> row = rgb.Slice(y * width * 3, width * 3);
            for (int x = 0; x < width; x++)
                ToRgbe(row[3 * x], row[3 * x + 1], row[3 * x + 2], pixels.AsSpan(4 * x, 4));

            if (!rle)
            {
                stream.Write(pixels);
                continue;
            }
            stream.Write(scanlineStart);
            for (int c = 0; c < 4; c++)
            {
                for (int x = 0; x < width; x++)
                    planar[x] = pixels[4 * x + c];
                int n = EncodeRuns(planar, encoded);
                stream.Write(encoded, 0, n);
            }
        }
    }

    /// <summary>Writes a Radiance HDR file atomically.</summary>
    public static void WriteFile(string path, float[] rgb, int width, int height)
    {
        ArgumentNullException.ThrowIfNull(rgb);
        LinearImageChecks.RequireRgb(rgb.Length, width, height);
        AtomicFileWriter.Write(path, stream => Write(stream, rgb, width, height));
    }

    /// <summary>Ward's float→RGBE conversion: mantissas scaled so the largest lies in [128, 255].</summary>
    public static void ToRgbe(float r, float g, float b, Span<byte> rgbe)
    {
        double dr = Sanitize(r), dg = Sanitize(g), db = Sanitize(b);
        double max = Math.Max(dr, Math.Max(dg, db));
        if (max < 1e-32)
        {
            rgbe[0] = rgbe[1] = rgbe[2] = rgbe[3] = 0;
            return;
        }
        int e = Math.ILogB(max) + 1;         // max = m · 2^e with m in [0.5, 1)
        if (e > 127)
        {
            e = 127;
            dr = Math.Min(dr, Math.ScaleB(255.0 / 256.0, e));
            dg = Math.Min(dg, Math.ScaleB(255.0 / 256.0, e));
            db = Math.Min(db, Math.ScaleB(255.0 / 256.0, e));
        }
        double scale = Math.ScaleB(256.0, -e);
        rgbe[0] = (byte)Math.Min(255.0, dr * scale);
        rgbe[1] = (byte)Math.Min(255.0, dg * scale);
        rgbe[2] = (byte)Math.Min(255.0, db * scale);
        rgbe[3] = (byte)(e + 128);
    }

    private static double Sanitize(float v) =>
        float.IsNaN(v) || v <= 0 ? 0.0 : float.IsPositiveInfinity(v) ? double.MaxValue : v;

    // Radiance "new" RLE for one channel plane: a count byte > 128 means (count − 128) copies of the next byte,
    // a count byte 1..128 means that many literal bytes follow. Runs shorter than 3 are not worth a run code.
    private static int EncodeRuns(ReadOnlySpan<byte> plane, Span<byte> output)
    {
        int o = 0, i = 0, n = plane.Length;
        while (i < n)
        {
            int run = RunLength(plane, i, n);
            if (run >= 3)
            {
                output[o++] = (byte)(128 + run);
                output[o++] = plane[i];
                i += run;
                continue;
            }
            int start = i;
            while (i < n && i - start < 128 && RunLength(plane, i, n) < 3)
                i++;
            output[o++] = (byte)(i - start);
            plane.Slice(start, i - start).CopyTo(output.Slice(o));
            o += i - start;
        }
        return o;
    }

    private static int RunLength(ReadOnlySpan<byte> plane, int i, int n)
    {
        int j = i + 1;
        while (j < n && j - i < 127 && plane[j] == plane[i])
            j++;
        return j - i;
    }
}
