using System;
using System.Buffers.Binary;
using System.Collections.Generic;
using System.IO;

namespace XPrimeRay.SceneHost.Output;

/// <summary>One header-data unit of a FITS file: planes of one element type, and the cards that describe them.</summary>
/// <param name="Name">EXTNAME of an extension (ignored for the primary HDU).</param>
/// <param name="Planes">Channels of equal type (float[] → BITPIX −32, int[] → 32, byte[] → 8); more than one makes NAXIS3.</param>
/// <param name="Cards">Extra header cards (provenance, comments).</param>
public sealed record FitsImage(string Name, IReadOnlyList<ImageChannel> Planes, FitsCards? Cards = null);

/// <summary>
/// FITS writer (FITS Standard 4.0): a primary image HDU and IMAGE extensions, big-endian samples, 2880-byte blocks.
/// Rows are written from the image's bottom row up, so FITS pixel (1, 1) is the bottom-left pixel and viewers such as
/// DS9 show the picture upright, as the standard's convention intends.
/// </summary>
public static class FitsWriter
{
    /// <summary>The FITS logical record length.</summary>
    public const int BlockBytes = 2880;

    public static void Write(Stream stream, int width, int height, FitsImage primary, IReadOnlyList<FitsImage> extensions)
    {
        ArgumentNullException.ThrowIfNull(stream);
        if (width <= 0 || height <= 0) throw new ArgumentException($"FITS dimensions must be positive, got {width}x{height}.");
        WriteHdu(stream, width, height, primary, extension: false, hasExtensions: extensions.Count > 0);
        foreach (FitsImage e in extensions) WriteHdu(stream, width, height, e, extension: true, hasExtensions: false);
    }

    private static void WriteHdu(Stream s, int width, int height, FitsImage image, bool extension, bool hasExtensions)
    {
        if (image.Planes.Count == 0) throw new ArgumentException($"FITS HDU '{image.Name}' has no plane.");
        Array first = image.Planes[0].Data;
        int bitpix = first switch { float[] => -32, int[] => 32, byte[] => 8, _ => throw new ArgumentException($"FITS HDU '{image.Name}' holds {first.GetType().Name}.") };
        foreach (ImageChannel p in image.Planes)
            if (p.Data.GetType() != first.GetType()) throw new ArgumentException($"FITS HDU '{image.Name}' mixes element types.");
        var cards = new FitsCards();
        if (extension) cards.String("XTENSION", "IMAGE");
        else cards.Logical("SIMPLE", true, "conforms to FITS Standard 4.0");
        cards.Integer("BITPIX", bitpix);
        cards.Integer("NAXIS", image.Planes.Count > 1 ? 3 : 2);
        cards.Integer("NAXIS1", width, "columns");
        cards.Integer("NAXIS2", height, "rows, bottom row first");
        if (image.Planes.Count > 1) cards.Integer("NAXIS3", image.Planes.Count, "planes");
        if (extension)
        {
            cards.Integer("PCOUNT", 0);
            cards.Integer("GCOUNT", 1);
            cards.String("EXTNAME", image.Name);
        }
        else if (hasExtensions) cards.Logical("EXTEND", true, "AOV extensions follow");
        for (int i = 0; i < image.Planes.Count; i++) cards.String($"PLANE{i + 1}", image.Planes[i].Name);
        if (image.Cards is { } extra) foreach (string c in extra.Cards) cards.Raw(c);
        byte[] head = cards.ToBlock();
        s.Write(head);

        int size = Math.Abs(bitpix) / 8;
        byte[] row = new byte[width * size];
        long written = 0;
        foreach (ImageChannel plane in image.Planes)
            for (int y = height - 1; y >= 0; y--)
            {
                for (int x = 0, p = y * width; x < width; x++, p++)
                {
                    Span<byte> to = row.AsSpan(x * size, size);
                    switch (plane.Data)
                    {
                        case float[] f: BinaryPrimitives.WriteSingleBigEndian(to, f[p * plane.Stride + plane.Offset]); break;
                        case int[] n: BinaryPrimitives.WriteInt32BigEndian(to, n[p * plane.Stride + plane.Offset]); break;
                        case byte[] b: to[0] = b[p * plane.Stride + plane.Offset]; break;
                    }
                }
                s.Write(row);
                written += row.Length;
            }
        int pad = (int)((BlockBytes - written % BlockBytes) % BlockBytes);
        s.Write(new byte[pad]);
    }
}
